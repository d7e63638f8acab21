% expected-no-diagnostics
% A pool in a #show term and in an aggregate element tuple.
% The .sol sidecar is what the clingo binary finds on this file itself.
q.
#show (a;b) : q.
#show f((1;2)).
c(N) :- N = #count{(a;b) : q}.
#show c/1.
