% tries: "no left turn at even junctions after the second", arithmetic on the junction number (T \ 2).
% class: a (route length), broken from 4 junctions on.
% expect: left,straight,right
% oracle: broken
% gate: not-proven
:- not cross_left(1).
:- not cross_straight(2).
:- not cross_right(3).
:- cross_left(T), T \ 2 = 0, T > 2.
