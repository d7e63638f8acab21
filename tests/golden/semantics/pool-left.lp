% expected-no-diagnostics
% A pool on the left of a comparison.
% The .sol sidecar is what the clingo binary finds on this file itself.
u(X) :- (1;2) = X.
v(X) :- (1;2) < X, X = 2..3.
