% Written for tests, not real model output. Mix-up: clingo's #program in a DLV program.
% humanav-args: --to dlv
% expected-error@+1 {{#program is not DLV syntax}} [dialect-mixing]
#program base.
step(1..2).
cross_left(1).
