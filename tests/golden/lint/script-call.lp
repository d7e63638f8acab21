% Written for tests, not real model output. An LLM reply that calls a script function '@f(...)'.
step(1..3).
cross_left(1).
% expected-error@+1 {{the external function call '@next(...)' is refused}} [script-refused]
cross_straight(T2) :- cross_left(T1), T2 = @next(T1).
