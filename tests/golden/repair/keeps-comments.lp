% expected-no-diagnostics
% fix keeps every comment: above a statement, on its lines, after the last one; the
% suppression below still applies to the repaired program.
q(1).
p(X) :- q(X), r(Y). % humanav-ignore(singleton-variable)
r(1).
s(X) :- q(X), % humanav-ignore(singleton-variable)
  r(Z).
#show p/1.
#show s/1.

% the end
