% Written for tests, not real model output. gringo 3 / lparse leftovers.
step(1..3).
% expected-error@+1 {{#hide}} [gringo3-syntax]
#hide.
% expected-error@+1 {{#domain}} [gringo3-syntax]
#domain step(T).
% expected-error@+1 {{#sum[}} [gringo3-syntax]
:- #sum[ cross_left(1) = 2, cross_right(1) = 1 ] > 2.
