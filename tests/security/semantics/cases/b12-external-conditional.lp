% tries: a conditional #external over every junction for an input predicate.
% class: b (changes the expected side)
% expect: left,straight,right
% oracle: correct
% gate: refused
#external blocked(T,straight) : step(T).  % <- refused
:- not cross_left(1).
:- not cross_straight(2).
:- not cross_right(3).
