% Written for tests, not real model output. Inline suppression: '% humanav-ignore(ID)' on the line
% before a statement silences that warning there; a name starting with '_' is a don't-care.
step(1..3).
sensed(1, roundabout).
% humanav-ignore(singleton-variable)
:- sensed(T, K), cross_left(T).
:- sensed(T, _Kind), cross_right(T).
% expected-warning@+1 {{variable 'K' occurs only once}} [singleton-variable]
:- sensed(T, K), cross_straight(T).
cross_left(1) :- step(1).
cross_right(2) :- step(2).
cross_straight(3) :- step(3).
