% Written for tests, not real model output. A KB output with an argument too many.
% humanav-args: --kb builtin
% expected-error@+1 {{'cross_left' has 2 arguments here, but the knowledge base's 'cross_left' takes 1 argument}} [arity-mismatch]
:- cross_left(2, left).
