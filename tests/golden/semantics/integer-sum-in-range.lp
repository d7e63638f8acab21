% expected-no-diagnostics
% Repeated tuples count once (set semantics), so this #sum stays inside 32 bits; the .sol sidecar is
% what the clingo binary finds on this file itself.
r :- #sum{2147483647,a; 2147483647,a} = 2147483647.
s :- #sum{2147483647,a; -2147483647,b} = 0.
