% GPT-4 puzzle form: D1=D2+25 :- match(C1,D1,S1), match(C2,D2,S2), C1="Leden", S2=75.
{match("Leden",D,75) : d(D)} = 1.
{match("Other",D,75) : d(D)} = 1.
d(25;50;75;100).
D1=D2+25 :- match(C1,D1,S1), match(C2,D2,S2), C1="Leden", S2=75, C2="Other".
