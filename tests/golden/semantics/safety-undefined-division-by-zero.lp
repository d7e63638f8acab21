% expected-no-diagnostics
% `X/0` and `X\0` divide by a literal 0: undefined for clingo 5.4.1, which drops these rules before
% its safety check; `X/(1-1)` is the same once simplified.
q(4). q(f(2)).
r(X) :- q(Y), Y = X/0.
s(X) :- q(X\0).
t(X) :- q(Y), Y = X/(1-1).
