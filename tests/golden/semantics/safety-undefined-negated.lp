% expected-no-diagnostics
% An undefined term drops the rule for clingo 5.4.1 whatever the literal: under `not`, under
% `not not`, in any comparison, in the head.
q(4).
p(4).
r(X) :- q(_), not p(a*X).
s(X) :- q(_), not not p(a*X).
t(X) :- q(Y), Y != a*X.
u(X) :- q(Y), Y < X*"s".
p(a*X) :- q(_).
