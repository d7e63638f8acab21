% Both bounds with an atom and a comparison.
p(1..3).
1 {a(X); b(X); X=2} 2 :- p(X).
