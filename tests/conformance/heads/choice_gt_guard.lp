% A > bound on the left.
p(1..2).
2 > {a(X); X=2} :- p(X).
