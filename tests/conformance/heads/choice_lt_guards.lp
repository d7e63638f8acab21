% Strict bounds on both sides.
p(1..2).
0 < {a(X); b(X); X=2} < 3 :- p(X).
