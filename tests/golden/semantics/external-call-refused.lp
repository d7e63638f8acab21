% Without a #script clingo makes @check(1) undefined and the constraint false: it would vanish, and
% plan would return the plans it forbids. humanav refuses the call where it stands.
cross_straight(1).
% expected-error@+1 {{the external function call '@check(...)' is refused: it runs script code}} [script-refused]
:- cross_straight(1), @check(1) = 1.
% expected-error@+1 {{the external function call '@f(...)' is refused}} [script-refused]
p(@f(1;2)).
