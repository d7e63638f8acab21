% Written for tests, not real model output. A step compared with an exit number.
% humanav-args: --kb builtin
% expected-error@+1 {{this compares 'T', a step}} [sort-mismatch]
:- take_exit(_, E), cross_left(T), T = E.
