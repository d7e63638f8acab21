% Written for tests, not real model output. Prolog-isms: member/2 and write/1 are Prolog library
% predicates; in ASP they are just undefined predicates (errors with --kb).
% humanav-args: --kb builtin
% expected-error@+1 {{'member/2' is not a predicate of the knowledge base}} [undefined-predicate]
:- cross_left(T), not member(T, allowed).
% expected-error@+1 {{'write/1' is not a predicate of the knowledge base}} [undefined-predicate]
:- cross_right(T), write(T).
