% Written for tests, not real model output. Prolog-isms: 'is', '\+', '=<', '\='.
step(1..3).
{ cross_left(T) } :- step(T).
% expected-error@+1 {{'is' is Prolog arithmetic}} [prolog-syntax]
next_step(T, N) :- step(T), N is T + 1.
% expected-error@+1 {{'\+' is Prolog negation}} [prolog-syntax]
straight(T) :- step(T), \+ cross_left(T).
% expected-error@+1 {{'=<' is Prolog}} [prolog-syntax]
:- cross_left(T), T =< 1.
% expected-error@+1 {{'\=' is Prolog}} [prolog-syntax]
:- cross_left(T1), cross_left(T2), T1 \= T2.
