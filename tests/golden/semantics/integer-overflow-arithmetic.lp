% Ground arithmetic that clingo 5.4.1 wraps silently is refused with its location.
% expected-error@+1 {{this arithmetic (2147483647 + 1) leaves clingo's 32-bit integers}} [integer-overflow]
r(X) :- X = 2147483647+1.
% expected-error@+1 {{this arithmetic (2 ** 31) leaves}} [integer-overflow]
r(X) :- X = 2**31.
% expected-error@+1 {{this arithmetic (65536 * 65536) leaves}} [integer-overflow]
r(65536*65536).
% expected-error@+1 {{this arithmetic (-2147483648 - 1) leaves}} [integer-overflow]
:- r(X), X < -2147483648 - 1.
% expected-error@+1 {{this arithmetic evaluates to 2147483648}} [integer-overflow]
r(|-2147483648|).
% expected-error@+1 {{this arithmetic (2147483647 + 1) leaves}} [integer-overflow]
r(X) :- X = (1;2147483647) + 1.
