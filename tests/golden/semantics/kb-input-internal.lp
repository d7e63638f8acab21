% humanav-command: plan
% humanav-args: --horizon 2 --constraints
% The handbook's internal predicates (the pose: stage/1, next_step/2, ...) are its own machinery.
% Defining one is refused (reading one is not, though nothing promises that it stays).
% expected-error@+1 {{the constraints define 'next_step/2', one of the knowledge base's internal predicates}} [kb-input-defined]
next_step(2, 3) :- cross_left(1).
:- not cross_left(1), stage(1).
