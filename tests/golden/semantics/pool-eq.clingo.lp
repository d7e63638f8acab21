% expected-no-diagnostics
% A pool after '=' keeps its parentheses: unparenthesised, 'X = a;b' is the body 'X = a; b'.
% The .sol sidecar is what the clingo binary finds on this file itself.
p(X) :- X = (a;b).
b.
