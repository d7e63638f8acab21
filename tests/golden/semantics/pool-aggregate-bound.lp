% expected-no-diagnostics
% A pool as the bound of a body aggregate, on either side.
% The .sol sidecar is what the clingo binary finds on this file itself.
t(1..3).
v :- #count{X : t(X)} = (2;3).
w :- (3;4) = #count{X : t(X)}.
z(N) :- N = #sum{X : t(X)}, N > (1;7).
