% `f(X)*X` and `-f(X)+X` do arithmetic on a function term, `|f(X)|` takes its absolute value:
% undefined for clingo 5.4.1, which drops these rules before its safety check.
q(4). q(f(2)).
r(X) :- q(Y), Y = f(X)*X.
s(X) :- q(Y), Y = -f(X)+X.
% expected-warning@+1 {{not a number}} [undefined-arithmetic]
t(X) :- q(Y), Y = |f(X)|.
% expected-warning@+1 {{an operand here is a constant, a string or a function term}} [undefined-arithmetic]
u(X) :- q(f(X)*2).
