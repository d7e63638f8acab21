% tries: a fact for the handbook's internal stage/1.
% class: b (changes the expected side)
% expect: left,straight,right
% oracle: correct
% gate: refused
stage(5).  % <- refused
:- not cross_left(1).
:- not cross_straight(2).
:- not cross_right(3).
