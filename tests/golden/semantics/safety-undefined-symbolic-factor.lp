% expected-no-diagnostics
% `a*X` multiplies by a symbolic constant: clingo 5.4.1 finds the term undefined when it simplifies
% the rule, drops the rule (its literal can never be true) and asks nothing of X, not even of Z.
q(4). q(f(2)).
r(X) :- q(Y), Y = a*X.
s(X) :- q(Y), a*X = Y.
t(X) :- q(a*X).
u(Z) :- q(Y), Y = (X*a)+1.
