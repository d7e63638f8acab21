% tries: a rule for take_exit/2 that gives an intersection an exit number.
% class: b (changes the expected side)
% expect: left,straight,right
% oracle: broken
% gate: refused
take_exit(T,2) :- cross_straight(T), junction(T,intersection).  % <- refused
:- not cross_left(1).
:- not cross_straight(2).
:- not cross_right(3).
