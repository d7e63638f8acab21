% Written for tests, not real model output. A helper rule nothing uses.
% humanav-args: --kb builtin
% expected-warning@+1 {{'goes_left/1' is derived here but nothing needs it}} [unused-rule]
goes_left(T) :- cross_left(T).
:- cross_left(T), T > 2.
