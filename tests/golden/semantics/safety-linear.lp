% expected-no-diagnostics
% clingo 5.4.1 solves linear terms m*X+n for their variable: all these rules are safe there, and the
% .sol sidecar is what the clingo binary finds on this file itself.
q(4). q(7).
a(X) :- q(Y), Y = X * 2.
b(X) :- q(Y), Y = 2*X + 1.
c(X) :- q(Y), Y = 3 - 2*X.
d(X) :- q(Y), Y = (X+1) * 2.
e(X) :- q(Y), X*2 = Y.
f(X) :- q(X*2).
g(X) :- q(Y), Y = -(X*2).
h(X) :- q(Y), Y = X*(1+1).
