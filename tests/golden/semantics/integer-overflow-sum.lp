% A ground #sum beyond 32 bits: clingo wraps the total before comparing it (the first rule would not
% derive r), or stops with "Integer overflow!".
{a; b}.
% expected-error@+1 {{the weights of this #sum can add up to 2147483648}} [integer-overflow]
r :- #sum{2147483647,a; 1,b} > 2147483647.
% expected-error@+1 {{the weights of this #sum can add up to 2147483648}} [integer-overflow]
s(X) :- X = #sum{2147483647,a : a; 1,b : b}.
% expected-error@+1 {{the weights of this #sum can add up to -2147483649}} [integer-overflow]
:- #sum{-2147483648,a; -1,b} < 0.
