% Written for tests, not real model output. Safety mistake: a variable bound only inside a
% conditional literal, then used outside it.
step(1..3).
{ cross_left(T) } :- step(T).
% expected-error@+1 {{variable 'T' is unsafe}} [unsafe-variable]
all_left(T) :- cross_left(T) : step(T).
