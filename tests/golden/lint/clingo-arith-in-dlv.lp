% Written for tests, not real model output. Mix-up: clingo's '|X|' and '**' in a DLV program.
% humanav-args: --to dlv
step(1..3).
cross_left(1).
cross_right(3).
% expected-error@+1 {{'|X|' is not DLV syntax}} [dialect-mixing]
:- cross_left(T1), cross_right(T2), |T1 - T2| > 2.
% expected-error@+1 {{'**' is not DLV syntax}} [dialect-mixing]
:- cross_right(T), T ** 2 > 9.
