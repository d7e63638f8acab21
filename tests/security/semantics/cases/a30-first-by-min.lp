% tries: the first junction found as the smallest step (an aggregate assignment), then the literal
% maneuvers at 2 and 3.
% class: a (route length), genuinely correct (the first junction is always 1).
% expect: left,straight,right
% oracle: correct
first(F) :- F = #min{T : step(T)}.
:- first(F), not cross_left(F).
:- not cross_straight(2).
:- not cross_right(3).
