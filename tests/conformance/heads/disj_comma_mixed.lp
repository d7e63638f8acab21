% Comma heads mixed with the other separators: every one of them is "or" in clingo.
p(1..2).
a(X) ; b(X), c(X) | X=2 :- p(X).
