% Written for tests, not real model output. A misspelt variable joins nothing.
step(1..3).
{ cross_left(T) ; cross_right(T) } = 1 :- step(T).
% expected-warning@+1 {{variable 'Stpe' occurs only once}} [singleton-variable]
:- cross_left(Step), cross_right(Stpe), Step < 3.
% expected-warning@+1 {{variable 'K' occurs only once}} [singleton-variable]
:- sensed(T, K), cross_left(T).
sensed(1, roundabout).
