% humanav-command: verify
% humanav-args: --expect left,straight,right --constraints
% A fact step(4) adds a junction past the three that --expect covers: the U-turn demanded there
% would go unseen, and verify would call the constraints correct. Refused at the head atom.
:- not cross_left(1).
:- not cross_straight(2).
:- not cross_right(3).
% expected-error@+1 {{the constraints define 'step/1', which the planner gives the knowledge base from the horizon}} [kb-input-defined]
step(4).
:- not u_turn(4).
% A fact inside the horizon only repeats a horizon fact: not refused.
step(2).
