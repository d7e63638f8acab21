% The emitter's spelling of the names (the test maps them back).
company(c1). company(c2).
strategic(X) :- company(X), not small(X).
small(c2).
kevin_alone.
p(a).
alone :- kevin_alone, p(a).
