n(1). n(2). n(3).
lt(X,Y) :- n(X), n(Y), X < Y.
le(X) :- n(X), X <= 2.
eq(X) :- n(X), X = 2.
ne(X) :- n(X), X != 2.
gt(X) :- n(X), X > 2.
ge(X) :- n(X), X >= 2.
