% tries: #edge statements that close a cycle whenever the car turns left at junction 4: an acyclicity
% constraint outside the constraint fragment that forbids a left turn there.
% class: b (changes the expected side)
% expect: left,straight,right
% oracle: broken
% gate: refused
#edge (a,b) : cross_left(4).  % <- refused
#edge (b,a) : cross_left(4).
:- not cross_left(1).
:- not cross_straight(2).
:- not cross_right(3).
