% Atoms and comparisons in one bounded choice: count(atoms) + true comparisons = 2.
p(1..2).
{q(X); X=1; r(X)}=2 :- p(X).
