% INT_MIN / -1 and INT_MIN \ -1 kill clingo 5.4.1 with SIGFPE: refused before the solver sees them.
% expected-error@+1 {{-2147483648 / -1 overflows clingo's 32-bit integers: clingo 5.4.1 dies of SIGFPE}} [integer-overflow]
r(X) :- X = -2147483648 / -1.
% expected-error@+1 {{-2147483648 \ -1 overflows}} [integer-overflow]
r(X) :- X = -2147483648 \ -1.
% expected-error@+1 {{-2147483648 / -1 overflows}} [integer-overflow]
r(X) :- X = (-2147483648..0) / (-5..-1).
