% Straight on at 1 (blocked: a detour), then left.
:- not cross_straight(1).
:- not cross_left(2).
