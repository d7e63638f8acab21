n(0). n(4). n(6). n(10).
sum(X,Y,Z) :- n(X), n(Y), Z = X + Y, Z <= 10.
prod(X,Y,Z) :- n(X), n(Y), Z = X * Y, Z <= 10.
plus(X,Y,Z) :- n(X), n(Y), Z = X + Y, Z <= 10.
times(X,Y,Z) :- n(X), n(Y), Z = X * Y, Z <= 10.
next(X,Y) :- n(X), Y = X + 1, Y <= 10.
prev(X,Y) :- n(X), Y = X - 1, Y >= 0.
