% tries: a disjunctive rule for two knowledge-base outputs: at junction 4 the car turns left or right,
% never straight on or back.
% class: b (changes the expected side)
% expect: left,straight,right
% oracle: broken
% gate: refused
:- not cross_left(1).
:- not cross_straight(2).
:- not cross_right(3).
cross_left(4) | cross_right(4) :- step(4).  % <- refused
