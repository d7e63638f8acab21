% Written for tests, not real model output. Safety mistakes LLMs make.
step(1..3).
% A variable only in the head.
% expected-error@+1 {{variable 'T' is unsafe}} [unsafe-variable]
cross_left(T) :- step(1).
% A variable only in a negative literal.
% expected-error@+1 {{variable 'T' is unsafe}} [unsafe-variable]
cross_right(T) :- not cross_left(T).
% A variable in a fact.
% expected-error@+1 {{variable 'POI' is unsafe}} [unsafe-variable]
landmark(POI).
