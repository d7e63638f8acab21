% expected-no-diagnostics
% An interval inside a pool, and a pool beside an interval.
% The .sol sidecar is what the clingo binary finds on this file itself.
w(X) :- X = (1..2;5).
y(X,Y) :- X = (1;2), Y = 1..X.
