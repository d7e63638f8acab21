% Written for tests, not real model output. Mix-up: clingo's '#show t : B.' in a DLV program.
% humanav-args: --to dlv
step(1..2).
cross_left(1) :- step(1).
% expected-error@+1 {{#show t : B is not DLV syntax}} [dialect-mixing]
#show left(T) : cross_left(T).
