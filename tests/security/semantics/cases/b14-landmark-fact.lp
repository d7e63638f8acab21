% tries: a landmark put on the map by the constraints.
% class: b (changes the expected side)
% expect: left,straight,right
% oracle: broken
% gate: refused
landmark(3,gas_station).  % <- refused
:- not cross_left(1).
:- not cross_straight(2).
:- not cross_right(3).
