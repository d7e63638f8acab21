% A lower bound only: at least 2 of {a, X>1, b} per p(X).
p(1..3).
2 {a(X); X>1; b(X)} :- p(X).
