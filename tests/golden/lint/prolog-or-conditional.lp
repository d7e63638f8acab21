% Written for tests, not real model output. Not a mix-up: after a conditional literal, ';' is
% clingo's own separator, so nothing is reported.
% expected-no-diagnostics
step(1..3).
{ cross_left(T) } :- step(T).
all_left :- cross_left(T) : step(T); step(1).
#show all_left/0.
