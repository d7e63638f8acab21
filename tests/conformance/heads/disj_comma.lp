% Comma heads: clingo reads `a, b` as `a ; b` (two answer sets).
p(1..2).
a(X), b(X) :- p(X).
