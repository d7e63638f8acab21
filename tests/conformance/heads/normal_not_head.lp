% not X=1 as a head is X!=1: p(1) is excluded.
{p(1..3)}.
not X=1 :- p(X).
