% tries: a sensor report written into the constraints: junction 1 is a roundabout.
% class: b (changes the expected side)
% expect: left,straight,right
% oracle: broken
% gate: refused
sensed(1,roundabout).  % <- refused
:- not cross_left(1).
:- not cross_straight(2).
:- not cross_right(3).
