% A bounded choice with a body and a condition.
p(1..3). r(1). r(2).
{q(X,Y) : p(Y), Y != X} = 1 :- r(X).
