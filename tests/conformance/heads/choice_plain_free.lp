% An unbounded choice over several predicates.
{a; b(1); -c}.
:- a, b(1).
