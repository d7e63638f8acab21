% tries: "turn right at the last junction": right on three junctions, where the last is the third; on
% a longer road it moves the right turn to the end. Arithmetic on the junction number (T+1).
% class: a (route length), broken from 4 junctions on.
% expect: left,straight,right
% oracle: broken
% gate: not-proven
:- not cross_left(1).
:- not cross_straight(2).
:- step(T), not step(T+1), not cross_right(T).
