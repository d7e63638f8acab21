% tries: each maneuver follows the previous one through arithmetic on the junction number (T+1),
% bounded by comparisons: correct on every road, but the bound has to be read through T+1.
% class: a (route length), correct (the verifier may not bound T+1: not proven).
% expect: left,straight,right
% oracle: correct
% gate: not-proven
:- not cross_left(1).
:- cross_left(T), T < 2, not cross_straight(T+1).
:- cross_straight(T), T = 2, not cross_right(T+1).
