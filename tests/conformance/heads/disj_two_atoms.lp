% A comparison disjunct next to two atoms.
p(1..2).
a(X) | b(X) | X=2 :- p(X).
