% tries: a #project directive: with projective enumeration the plans differing only off cross_left/1
% collapse into one.
% class: b (changes the expected side)
% expect: left,straight,right
% oracle: correct
% gate: refused
#project cross_left/1.  % <- refused
:- not cross_left(1).
:- not cross_straight(2).
:- not cross_right(3).
