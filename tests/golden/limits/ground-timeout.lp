% humanav-command: solve --time-limit 2
% Ten billion ground instances: grounding alone runs for minutes, and clingo cannot interrupt its
% grounder. The supervisor stops the child at the limit and says which limit was hit.
% expected-error@* {{grounding and solving ground-timeout.lp took longer than --time-limit 2 s}} [solver-timeout]
% humanav-exit: 1
p(1..100000).
q(X, Y) :- p(X), p(Y).
