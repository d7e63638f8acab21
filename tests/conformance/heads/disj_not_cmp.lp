% not X<2 in a disjunction: X>=2 holds, so only p(1) derives r.
p(1..3).
r(X) ; not X<2 :- p(X).
