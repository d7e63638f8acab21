% Written for tests, not real model output. After a condition ',' continues the condition: `a` under
% `c, b` is one conditional literal, not a comma head (clingo: b is never derived, so `a` is false
% and the constraint fires).
% expected-no-diagnostics
c.
b :- c.
a : c, b :- c.
:- not a.
