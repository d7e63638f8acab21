% A != bound.
p(1..2).
{a(X); X=1} != 1 :- p(X).
