% Written for tests, not real model output. With --horizon 3, a step 5 never happens.
% humanav-args: --kb builtin --horizon 3
% expected-error@+1 {{argument 1 of 'cross_right(step)' must be a step (a junction, 1..3), not '5'}} [sort-mismatch]
:- not cross_right(5).
