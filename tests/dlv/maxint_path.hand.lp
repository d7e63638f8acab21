arc(a,b,7). arc(b,a,7). arc(b,c,6).
path(X,Y,C) :- arc(X,Y,C).
path(X,Y,C) :- arc(X,Z,C1), path(Z,Y,C2), C = C1 + C2, C <= 20.
