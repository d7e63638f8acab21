num(0).
num(Y) :- num(X), Y = X + 1, Y <= 5.
top(X) :- num(X), not num(Y), Y = X + 1, Y <= 5.
