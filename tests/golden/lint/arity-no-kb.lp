% Written for tests, not real model output. One name used with two arities, without --kb.
step(1..3).
{ turn(T, left) ; turn(T, right) } = 1 :- step(T).
% expected-warning@+1 {{'turn' is used with 1 argument here, but it is defined with 2 arguments ('turn/2')}} [arity-mismatch]
:- turn(2).
