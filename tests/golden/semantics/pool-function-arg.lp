% expected-no-diagnostics
% Pools inside function terms and arithmetic.
% The .sol sidecar is what the clingo binary finds on this file itself.
p(f(1;2)).
p(g((1;2),3)).
p(X) :- X = -(1;2).
p(X) :- X = (1;2) + (10;20).
p(|(-1;-2)|).
