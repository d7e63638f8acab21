% Written for tests, not real model output. Without --kb an undefined predicate is a warning, with
% a did-you-mean from the program's own predicates.
step(1..3).
{ cross_left(T) } :- step(T).
% expected-warning@+1 {{'cross_lft/1' is used but no rule, fact or #external defines it, so it is always false; did you mean 'cross_left/1'?}} [undefined-predicate]
:- cross_lft(T), T > 2.
