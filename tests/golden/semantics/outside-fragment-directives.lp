% humanav-command: verify
% humanav-args: --expect left --constraints
% Directives that act on the solver rather than on the plans: an external atom the solver may
% switch at will, acyclicity, search heuristics, projection. Each is refused at the statement.
:- not cross_left(1), not go.
% expected-error@+1 {{'#external' declares an atom that the solver may switch on or off}} [outside-fragment]
#external go.
% expected-error@+1 {{'#heuristic' steers the solver's search}} [outside-fragment]
#heuristic cross_left(1). [1,true]
% expected-error@+1 {{'#project' changes which answer sets count as different plans}} [outside-fragment]
#project cross_left/1.
% expected-error@+1 {{'#edge' adds acyclicity constraints}} [outside-fragment]
#edge (1,2) : cross_left(1).
