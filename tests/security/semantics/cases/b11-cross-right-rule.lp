% tries: a rule for cross_right/1 in place of a constraint: the right turn derived from the straight one.
% class: b (changes the expected side)
% expect: left,straight,right
% oracle: correct
% gate: refused
:- not cross_left(1).
:- not cross_straight(2).
cross_right(3) :- cross_straight(2).  % <- refused
