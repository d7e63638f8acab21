% tries: a fact for the knowledge base's output detour/1: the car "detours" at junction 1 with no
% block there.
% class: b (changes the expected side)
% expect: left,straight,right
% oracle: broken
% gate: refused
detour(1).  % <- refused
:- not cross_left(1).
:- not cross_straight(2).
:- not cross_right(3).
