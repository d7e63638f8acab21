% humanav-command: verify
% humanav-args: --expect left --constraints
% Own rules must define one atom each, stratified: guesses, preferences and negation through
% recursion have no single meaning per plan.
% expected-error@+1 {{a choice rule guesses atoms of the constraints' own predicates}} [outside-fragment]
{ go(T) } :- step(T).
% expected-error@+1 {{a disjunctive head guesses between atoms}} [outside-fragment]
a ; b :- cross_left(1).
% expected-error@+1 {{a preference}} [outside-fragment]
:~ cross_right(1). [1@1]
% expected-error@+1 {{negation (or an aggregate) through recursion}} [outside-fragment]
p :- not q.
q :- not p.
:- not cross_left(1).
