% expected-no-diagnostics
% A pool as the weight of a weak constraint and in its tuple.
% The .sol sidecar is what the clingo binary finds on this file itself.
{ q(1..2) }.
:- not q(1), not q(2).
:~ q(X). [(1;2)@1, X, (a;b)]
