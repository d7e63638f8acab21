% clingo leaves 1/0 undefined and makes the literal false ("info: operation undefined"); humanav
% keeps that meaning and warns. The .sol sidecar is what the clingo binary finds on this file itself.
b.
% expected-warning@+1 {{division by zero is undefined: clingo makes the literal that holds it false}} [undefined-arithmetic]
r(X) :- X = 1/0.
% expected-warning@+1 {{modulo by zero is undefined}} [undefined-arithmetic]
r(5\0).
% expected-warning@+1 {{0 raised to a negative power is undefined}} [undefined-arithmetic]
:- b, 0**(-1) = 0.
% expected-warning@+1 {{an operand here is a constant, a string or a function term}} [undefined-arithmetic]
s(a+1).
t(-a).
