% Written for tests, not real model output. Mix-up: Prolog's ';' as "or" in a rule body.
step(1..2).
{ cross_left(T) ; cross_right(T) } = 1 :- step(T).
% "The car turns at junction T if it turns left or right there."
% expected-error@+1 {{';' between body literals is Prolog's 'or'}} [prolog-syntax]
turns(T) :- cross_left(T) ; cross_right(T).
:- not turns(1).
