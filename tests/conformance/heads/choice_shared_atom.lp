% The same atom chosen in two rules.
{a} :- b.
{a}.
{b}.
