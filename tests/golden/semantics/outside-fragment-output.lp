% humanav-command: verify
% humanav-args: --expect left,straight,right --constraints
% A fact for a knowledge-base output: `detour(1).` switches the handbook's detour rules on where no
% road is blocked, for the constrained and the expected plans alike. Refused at the atom, with the
% constraint a fact for an output would mean.
:- not cross_left(1).
:- not cross_straight(2).
:- not cross_right(3).
% expected-error@+1 {{the constraints define 'detour/1', which the knowledge base derives}} [outside-fragment]
detour(1).
