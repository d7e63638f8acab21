% humanav-command: emit --to dlv
% humanav-args: --from clingo
% expected-no-diagnostics
% clingo's comparison heads for DLV: a comparison head is the constraint with the negated
% comparison, a comparison disjunct moves into the body negated, and comparison choice elements
% split the rule by which of them hold.
p(1..3).
X < 3 :- p(X).
q(X) ; X = 1 :- p(X).
{X = 1; X = 2} = 1 :- p(X).
