% humanav-command: plan
% humanav-args: --horizon 1 --constraints
% The planner's guard atoms are hv_on(I): a user atom of that name would switch one on for good.
% expected-error@+1 {{the predicate 'hv_on/1' is one of the planner's own atoms}} [reserved-name]
hv_on(1).
:- cross_left(1).
