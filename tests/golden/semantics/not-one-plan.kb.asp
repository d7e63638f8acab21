% A knowledge base without the handbook's "one maneuver at each junction": every junction is a
% roundabout where the car both turns left and turns back.
junction(T, roundabout) :- step(T).
cross_left(T) :- step(T).
u_turn(T) :- step(T).
