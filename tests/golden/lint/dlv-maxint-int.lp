% Written for tests, not real model output. Mix-up: DLV's #maxint and #int in clingo code.
% humanav-args: --to clingo
% expected-error@+1 {{#maxint is not clingo syntax}} [dialect-mixing]
#maxint = 3.
% expected-error@+1 {{#int(X) is not clingo syntax}} [dialect-mixing]
step(T) :- #int(T), T > 0.
