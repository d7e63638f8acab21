% A bound that is a variable.
n(1). n(2).
{a(N); b(N); N=1} = N :- n(N).
