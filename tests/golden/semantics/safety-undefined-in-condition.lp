% Inside an aggregate element, a conditional literal or a choice element, clingo 5.4.1 drops only
% the element whose term is undefined: the rule itself is still checked.
q(4).
p(4).
% The element is gone (its V asks nothing), X in the head is still unbound.
% expected-error@+1 {{variable 'X' is unsafe}} [unsafe-variable]
r(X) :- q(_), 1 { p(a*X) : not p(V+V) }.
c :- q(_), #count{ Z : p(a*Z), not p(V+V) } > 0.
% An undefined condition drops the conditional literal: X in the head is unbound.
% expected-error@+1 {{variable 'X' is unsafe}} [unsafe-variable]
r(X) :- q(_), p(X) : q(Z*"s"+Z).
d :- q(_), p(X) : q(a*X), not p(V+V).
{ e(X) : p(a*X), not p(V+V) } :- q(_).
