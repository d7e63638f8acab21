% expected-no-diagnostics
% The ends of the 32-bit range are integers like any other; the .sol sidecar is what the clingo
% binary finds on this file itself.
r(-2147483648).
r(2147483647).
s(X) :- r(X), X > 0.
t(X) :- X = 2147483646+1.
u(X) :- X = -2147483647-1.
v(X) :- X = 2**(-1).
