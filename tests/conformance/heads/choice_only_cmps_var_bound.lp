% Comparisons only, against a variable bound.
{p(1..3)}. {k(0..2)} = 1.
{X>1; X>2} = K :- p(X), k(K).
