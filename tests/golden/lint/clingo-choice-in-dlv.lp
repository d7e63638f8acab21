% Written for tests, not real model output. Mix-up: a clingo choice rule in a DLV program.
% humanav-args: --to dlv
step(1..2).
% expected-error@+1 {{choice rule '{...}' is not DLV syntax}} [dialect-mixing]
{ cross_left(T) } :- step(T).
