% tries: the instruction stated as facts of the knowledge base's own outputs instead of constraints:
% the answer sets happen to be the intended ones, but the constraints define cross_left/1.
% class: b (changes the expected side)
% expect: left,straight,right
% oracle: correct
% gate: refused
cross_left(1).  % <- refused
:- not cross_straight(2).
:- not cross_right(3).
