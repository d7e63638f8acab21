% Written for tests, not real model output. A misspelt KB input.
% humanav-args: --kb builtin
% expected-error@+1 {{did you mean 'sensed/2'?}} [undefined-predicate]
:- sensd(T, roundabout), cross_left(T).
