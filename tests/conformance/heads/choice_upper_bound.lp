% An upper bound only.
p(1..2).
{a(X); X=1; X<5} 2 :- p(X).
