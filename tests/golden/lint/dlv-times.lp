% Written for tests, not real model output. Mix-up: DLV's #times aggregate in clingo code.
% humanav-args: --to clingo
step(1..3).
exit_taken(1, 2).
% expected-error@+1 {{#times is not clingo syntax}} [dialect-mixing]
:- #times{ N, T : exit_taken(T, N) } > 6.
