% Written for tests, not real model output. Mix-up: a fact without its final '.'.
step(1..3).
% expected-error@+1 {{expected '.'}} [missing-period]
cross_left(1)
cross_straight(2).
