% --from auto says which dialect it chose when the features are mixed.
% expected-note@+3 {{--from auto: reading the input as clingo}} [dialect-inferred]
% expected-warning@+1 {{the program mixes dialects}} [dialect-mixing]
a v b.
{ c }.
