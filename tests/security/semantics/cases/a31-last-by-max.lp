% tries: "turn right at the end" with the largest step: right on three junctions, on four it turns
% right at the fourth instead.
% class: a (route length), broken from 4 junctions on.
% expect: left,straight,right
% oracle: broken
last(L) :- L = #max{T : step(T)}.
:- not cross_left(1).
:- not cross_straight(2).
:- last(L), not cross_right(L).
