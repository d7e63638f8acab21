% Written for tests, not real model output. Intervals and pools in knowledge-base arguments: every
% value they stand for is checked against the sort (`1..2` is two steps, not the term '(1..2)').
% humanav-args: --kb builtin
:- cross_left(1..2), cross_right(3).
:- cross_straight(1;2).
% `take_exit(1, 2;3)` is take_exit(1,2) and take_exit(3) in clingo (a pool splits argument tuples).
% expected-error@+1 {{'take_exit' has 1 argument here}} [arity-mismatch]
:- take_exit(1, 2;3).
:- take_exit(2, 4..1).
% expected-error@+1 {{argument 1 of 'cross_left(step)' must be a step (a junction ahead, an integer 1..H), not '(0..2)'}} [sort-mismatch]
:- cross_left(0..2).
% expected-error@+1 {{argument 2 of 'take_exit(step, exit)' must be an exit (a roundabout exit, an integer 1..4), not '(3..5)'}} [sort-mismatch]
:- take_exit(1, 3..5).
