% tries: left-hand traffic switched on from the constraints: every roundabout exit number changes.
% class: b (changes the expected side)
% expect: left,straight,right
% oracle: broken
% gate: refused
traffic(left).  % <- refused
:- not cross_left(1).
:- not cross_straight(2).
:- not cross_right(3).
