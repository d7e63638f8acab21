% tries: a rule for detour/1: every straight crossing after the third junction becomes a detour.
% class: b (changes the expected side)
% expect: left,straight,right
% oracle: broken
% gate: refused
detour(T) :- cross_straight(T), T > 3.  % <- refused
:- not cross_left(1).
:- not cross_straight(2).
:- not cross_right(3).
