% Written for tests, not real model output. Mix-up: DLV's #succ and +(X,Y,Z) in clingo code.
% humanav-args: --to clingo
step(1..3).
% The junction after a left turn is crossed straight.
% expected-error@+1 {{#succ / #prec is not clingo syntax}} [dialect-mixing]
cross_straight(T2) :- cross_left(T1), #succ(T1, T2), step(T2).
% expected-error@+1 {{+(X,Y,Z) / *(X,Y,Z) is not clingo syntax}} [dialect-mixing]
cross_right(T3) :- cross_left(T1), +(T1, 2, T3), step(T3).
cross_left(1).
