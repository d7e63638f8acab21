% A disjunction of comparisons only is a constraint: neither holds for p(2).
{p(1..3)}.
X=1 ; X=3 :- p(X).
