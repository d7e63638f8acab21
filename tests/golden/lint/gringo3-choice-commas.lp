% Written for tests, not real model output. gringo 3 leftovers: commas in a choice, #minimize[...], #avg.
step(1).
% expected-error@+1 {{,}} [gringo3-syntax]
1 { cross_left(1), cross_right(1) } 1.
% expected-error@+1 {{#minimize[}} [gringo3-syntax]
#minimize[ cross_left(1) = 2 ].
