% --max-diagnostics 3: the first three warnings of the file are shown, in the order of their
% location, and one note says how many were left out.
% humanav-args: --max-diagnostics 3
% expected-warning@+4 {{variable 'A' occurs only once}} [singleton-variable]
% expected-warning@+3 {{variable 'B' occurs only once}} [singleton-variable]
% expected-warning@+2 {{variable 'C' occurs only once}} [singleton-variable]
% expected-note@* {{2 more warnings in max-diagnostics.lp were not shown: the first 3 errors and the first 3 warnings of each file are shown}} [too-many-diagnostics]
q :- p(A, B, C, D, E).
p(1, 2, 3, 4, 5).
