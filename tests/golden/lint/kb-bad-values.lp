% Written for tests, not real model output. Values the KB does not know.
% humanav-args: --kb builtin
% expected-error@+1 {{argument 2 of 'take_exit(step, exit)' must be an exit}} [sort-mismatch]
:- take_exit(2, 5).
% expected-error@+1 {{argument 2 of 'blocked(step, direction)' must be a direction}} [sort-mismatch]
:- blocked(1, up), cross_straight(1).
% expected-error@+1 {{argument 2 of 'sensed(step, junction_kind)' must be a junction_kind}} [sort-mismatch]
:- sensed(1, roundabut), cross_left(1).
