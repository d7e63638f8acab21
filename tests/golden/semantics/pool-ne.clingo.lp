% expected-no-diagnostics
% A pool after '!=': one rule per alternative, as gringo unpools it.
% The .sol sidecar is what the clingo binary finds on this file itself.
r(a;b;c).
q(X) :- X != (a;b), r(X).
