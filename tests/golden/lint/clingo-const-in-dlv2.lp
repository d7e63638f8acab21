% Written for tests, not real model output. Mix-up: #const and a symbolic range 1..n in DLV2 code.
% humanav-args: --to dlv2
% expected-error@+1 {{#const is not DLV2 syntax}} [dialect-mixing]
#const n = 3.
% expected-error@+1 {{interval with non-literal bounds is not DLV2 syntax}} [dialect-mixing]
step(1..n).
