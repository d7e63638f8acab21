% A comparison head with an aggregate in the body.
{p(1..4)}.
N>1 :- N = #count{X : p(X)}.
