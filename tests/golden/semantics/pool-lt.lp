% expected-no-diagnostics
% A pool after '<'.
% The .sol sidecar is what the clingo binary finds on this file itself.
t(1..3).
s(X) :- X < (2;3), t(X).
