% clingo reads 2147483648 as -2147483648 without a word; humanav refuses it where it stands.
% expected-error@+1 {{the integer 2147483648 is outside clingo's 32-bit integers}} [integer-out-of-range]
r(2147483648).
% expected-error@+1 {{the integer -2147483649 is outside}} [integer-out-of-range]
r(-2147483649).
% expected-error@+1 {{the integer 4294967295 is outside}} [integer-out-of-range]
r(0xFFFFFFFF).
% expected-error@+1 {{the integer 3000000000 is outside}} [integer-out-of-range]
:- p(X), X > 3000000000.
