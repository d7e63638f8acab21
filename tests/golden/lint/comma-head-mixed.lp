% Written for tests, not real model output. ',' and ';' in one head: all of it is "or" in clingo.
c.
% expected-warning@+1 {{this rule derives one of 'a', 'b', 'd', not all 3}} [comma-head]
a ; b, d :- c.
