% A small GPT-4-style puzzle: three people, three slots, constraints as comparison heads.
person("Ann"; "Bob"; "Cy").
slot(1..3).
{at(P,S) : slot(S)} = 1 :- person(P).
S1!=S2 :- at(P1,S1), at(P2,S2), P1<P2.
S<3 :- at("Ann",S).
{S=1; S=3}=1 :- at("Bob",S).
