% A #const may stand for a number: then `a*X` is linear (safe) and `a*X*X` is not (unsafe), as for
% clingo 5.4.1, which substitutes the constant before it simplifies.
#const a = 2.
q(4).
r(X) :- q(Y), Y = a*X.
% expected-error@+1 {{variable 'X' is unsafe}} [unsafe-variable]
s(X) :- q(Y), Y = a*X*X.
