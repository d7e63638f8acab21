% q(X) ; X=1 :- p(X): q holds for every p but 1.
p(1..3).
q(X) ; X=1 :- p(X).
