% Written for tests, not real model output. With #show, a derived predicate nothing shows or reads.
step(1..3).
{ cross_left(T) } :- step(T).
% expected-warning@+1 {{'left_count/1' is derived here but nothing needs it}} [unused-rule]
left_count(N) :- N = #count{ T : cross_left(T) }.
#show cross_left/1.
