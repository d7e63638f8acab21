% Written for tests, not real model output. Mix-up: DLV's weak constraint weight [W:L] in clingo code.
% humanav-args: --to clingo
% Prefer plans without a left turn at any junction.
step(1..3).
{ cross_left(T) } :- step(T).
% expected-error@+1 {{weak constraint '[W:L]' is not clingo syntax}} [dialect-mixing]
:~ cross_left(T). [1:1]
