% #const values are folded into the statements after them.
#const n = 2147483647.
% expected-error@+1 {{this arithmetic (2147483647 + 1) leaves}} [integer-overflow]
p(n+1).
% expected-error@+1 {{an interval ending at 2147483647}} [integer-overflow]
q(1..n).
