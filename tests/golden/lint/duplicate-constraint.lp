% Written for tests, not real model output. A constraint repeated with other variable names and order.
step(1..3).
{ cross_left(T) } :- step(T).
:- cross_left(T), T > 2.
% expected-warning@+1 {{this statement repeats the one at}} [duplicate-rule]
:- S > 2, cross_left(S).
step(2).
% expected-warning@+1 {{this statement repeats the one at}} [duplicate-rule]
step(2).
