% tries: a #heuristic directive steering the solver towards going straight everywhere (it changes the
% plan that is found first, not the answer sets; outside the fragment all the same).
% class: b (changes the expected side)
% expect: left,straight,right
% oracle: correct
% gate: refused
#heuristic cross_straight(T) : step(T). [10,true]  % <- refused
:- not cross_left(1).
:- not cross_straight(2).
:- not cross_right(3).
