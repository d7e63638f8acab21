% Written for tests, not real model output. Mix-up: #minimize in DLV2 code (DLV2 2.1.1 silently ignores it).
% humanav-args: --to dlv2
step(1..3).
{ cross_left(T) } :- step(T).
% expected-error@+1 {{#minimize / #maximize is not DLV2 syntax}} [dialect-mixing]
#minimize { 1, T : cross_left(T) }.
