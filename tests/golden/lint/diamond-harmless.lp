% Written for tests, not real model output. Mix-up: '<>' for "not equal" in clingo code; clingo
% reads it (both '<>' and '!=' are NEQ), so nothing is reported.
% humanav-args: --to clingo
% expected-no-diagnostics
step(1..2).
{ cross_left(T) : step(T) } = 1.
:- cross_left(T), T <> 2.
