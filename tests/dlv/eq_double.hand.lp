s(1..6).
q(X) :- s(X), Y < X, Y = 5, s(Y).
