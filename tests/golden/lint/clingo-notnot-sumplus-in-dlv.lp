% Written for tests, not real model output. Mix-up: clingo's 'not not' and '#sum+' in a DLV program.
% humanav-args: --to dlv
step(1..2).
% expected-error@+1 {{choice rule '{...}' is not DLV syntax}} [dialect-mixing]
{ cross_left(T) } :- step(T).
% expected-error@+1 {{'not not' is not DLV syntax}} [dialect-mixing]
left_somewhere :- step(T), not not cross_left(T).
% expected-error@+1 {{#sum+ is not DLV syntax}} [dialect-mixing]
:- #sum+{ T : cross_left(T) } > 2.
