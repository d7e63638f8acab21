% Written for tests, not real model output. clingo's ',' disjunction in a program read as DLV2.
% humanav-args: --from dlv2
c.
% expected-error@+1 {{disjunction ',' (clingo) is not DLV2 syntax}} [dialect-feature]
a, b :- c.
