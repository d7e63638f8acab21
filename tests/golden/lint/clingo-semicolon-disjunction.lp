% Written for tests, not real model output. Mix-up: clingo's ';' disjunction in a DLV program.
% humanav-args: --to dlv
step(1).
% expected-error@+1 {{disjunction ';' is not DLV syntax}} [dialect-mixing]
cross_left(1) ; cross_right(1) :- step(1).
