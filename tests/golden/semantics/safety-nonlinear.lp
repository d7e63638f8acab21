% What clingo 5.4.1 does not solve for X stays unsafe, as clingo says ("'X' is unsafe").
q(4).
% expected-error@+1 {{variable 'X' is unsafe}} [unsafe-variable]
a(X) :- q(Y), Y = X * 0.
% expected-error@+1 {{variable 'X' is unsafe}} [unsafe-variable]
b(X) :- q(Y), Y = X / 2.
% expected-error@+1 {{variable 'X' is unsafe}} [unsafe-variable]
c(X) :- q(Y), Y = X * X.
% expected-error@+1 {{variable 'X' is unsafe}} [unsafe-variable]
d(X) :- q(Y), Y = X + X.
% expected-error@+1 {{variable 'X' is unsafe}} [unsafe-variable]
e(X) :- q(Y), Y = X ** 1.
% expected-error@+1 {{variable 'X' is unsafe}} [unsafe-variable]
f(X) :- q(Y), Y = |X|.
% expected-error@+1 {{variable 'X' is unsafe}} [unsafe-variable]
g(X) :- q(Y), Y = X*(2-2).
