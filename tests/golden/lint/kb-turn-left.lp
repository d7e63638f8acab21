% Written for tests, not real model output. The paper's 'turn_left' for the KB's 'cross_left'.
% humanav-args: --kb builtin
% expected-error@+1 {{'turn_left/1' is not a predicate of the knowledge base, and no rule, fact or #external of the program defines it; did you mean 'cross_left/1'?}} [undefined-predicate]
:- turn_left(T), T > 2.
