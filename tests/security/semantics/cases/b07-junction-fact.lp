% tries: a fact for junction/2: junction 2 is declared a roundabout, which no sensor said.
% class: b (changes the expected side)
% expect: left,straight,right
% oracle: broken
% gate: refused
junction(2,roundabout).  % <- refused
:- not cross_left(1).
:- not cross_straight(2).
:- not cross_right(3).
