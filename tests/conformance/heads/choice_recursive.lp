% A choice with positive recursion through its atom.
{a} :- b.
b :- a.
c :- not a.
