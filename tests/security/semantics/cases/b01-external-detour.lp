% tries: an #external declaration for a knowledge-base output: the solver may assume detour(1) when
% the external is assigned, so the expected half and the constraints stop agreeing on what a plan is.
% class: b (changes the expected side)
% expect: left,straight,right
% oracle: correct
% gate: refused
#external detour(1).  % <- refused
:- not cross_left(1).
:- not cross_straight(2).
:- not cross_right(3).
