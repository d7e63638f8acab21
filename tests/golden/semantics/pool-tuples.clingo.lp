% expected-no-diagnostics
% Pools of tuples in one argument versus a pool of argument lists.
% The .sol sidecar is what the clingo binary finds on this file itself.
p((1,2;3,4)).
q(1,2).
q(3,4).
r(X) :- X = (1,2;3).
t((a,);b).
