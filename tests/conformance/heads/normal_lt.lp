% A comparison head is the constraint with the negated comparison: X<3 :- p(X) is :- p(X), X>=3.
p(1). p(2). {p(3)}.
X<3 :- p(X).
