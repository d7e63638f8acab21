% Written for tests, not real model output. Mix-up: ',' between head atoms for "and"; clingo reads
% it as "or" (`c. a, b :- c.` has two answer sets), so the car may turn left without slowing down.
step(1..3).
% expected-warning@+1 {{this rule derives 'cross_left(1)' or 'slow(1)', not both}} [comma-head]
cross_left(1) | slow(1) :- step(1).
:- slow(2).
