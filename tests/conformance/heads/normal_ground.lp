% A ground comparison head: 1<2 holds, so the rule says nothing; 2<1 kills the models with b.
{a; b}.
1<2 :- a.
2<1 :- b.
