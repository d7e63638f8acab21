% Without bounds a comparison element changes nothing.
p(1..2).
{a(X); X=1} :- p(X).
