% Written for tests, not real model output. Mix-up: DLV's 'v' and clingo's choice rule in one program,
% without --to: the program mixes two dialects.
step(1..2).
% expected-warning@+1 {{the program mixes dialects: disjunction 'v' is DLV syntax}} [dialect-mixing]
cross_left(1) v cross_straight(1).
{ cross_right(T) } :- step(T).
