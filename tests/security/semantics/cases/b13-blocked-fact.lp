% tries: a block reported by the constraints: straight ahead at junction 2 is closed, forcing a detour.
% class: b (changes the expected side)
% expect: left,straight,right
% oracle: broken
% gate: refused
blocked(2,straight).  % <- refused
:- not cross_left(1).
:- not cross_straight(2).
:- not cross_right(3).
