% Written for tests, not real model output. Lower-case "variables" (issue #311): 't1' is a constant.
% humanav-args: --kb builtin
% expected-error@+1 {{argument 1 of 'cross_left(step)' must be a step}} [sort-mismatch]
:- cross_left(t1), cross_right(T2), T2 < 2.
