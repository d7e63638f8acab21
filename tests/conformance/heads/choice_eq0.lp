% GPT-4 form: {C1=C2; D1=D2}=0 says none of the comparisons holds.
{a(1..3)}.
{b(1..3)}.
{X=Y; X=Y+1}=0 :- a(X), b(Y).
