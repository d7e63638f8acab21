% Two equal comparison elements count twice (clingo 5.4.1), so a(1) must stay false.
p(1). q(2).
{X=1; X=1; a(X)} = 2 :- p(X).
{Y=2; b(Y)} = 1 :- q(Y).
