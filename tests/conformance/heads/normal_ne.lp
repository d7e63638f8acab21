% X!=Y as a head: no two distinct q atoms may hold together.
{q(1..3)}.
X!=Y :- q(X), q(Y), X<Y.
