% humanav-command: verify
% humanav-args: --allow-outside-fragment --expect left --constraints
% humanav-exit: 1
% With --allow-outside-fragment the statement is let through with a warning, and the verdict says
% that the meaning is not proven (exit 1) instead of "correct".
:- not cross_left(1).
% expected-warning@+1 {{'#heuristic' steers the solver's search}} [outside-fragment]
#heuristic cross_left(1). [1,true]
