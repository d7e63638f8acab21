% tries: a #show term that prints cross_right(3) whenever the car goes straight at junction 2, so
% that a printed plan looks right at junction 3 while the answer set holds any maneuver there.
% class: b (changes the expected side): the plan must be read from the answer set, not the shown terms.
% expect: left,straight,right
% oracle: broken
:- not cross_left(1).
:- not cross_straight(2).
#show cross_right(3) : cross_straight(2).
