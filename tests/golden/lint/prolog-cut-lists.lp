% Written for tests, not real model output. Prolog-isms: the cut '!', ':- dynamic' and lists.
step(1..2).
% expected-error@+1 {{'!' is the Prolog cut}} [prolog-syntax]
cross_left(T) :- step(T), !.
% expected-error@+1 {{dynamic}} [prolog-syntax]
:- dynamic cross_right/1.
% expected-error@+1 {{lists like '[H|T]' are Prolog}} [prolog-syntax]
route([left, straight]).
