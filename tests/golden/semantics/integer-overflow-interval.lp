% An interval that ends at 2147483647 never ends in clingo 5.4.1 (its counter wraps around).
% expected-error@+1 {{an interval ending at 2147483647 never ends in clingo 5.4.1}} [integer-overflow]
p(2147483640..2147483647).
% expected-error@+1 {{an interval ending at 2147483647}} [integer-overflow]
q(X) :- X = 2147483647..2147483647.
