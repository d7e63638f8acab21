% <= and >= heads.
{p(1..4)}.
X<=3 :- p(X).
X>=2 :- p(X).
