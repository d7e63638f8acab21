% A plain program file is parsed whole: a prose-like line is a syntax error, as in clingo, and is
% never dropped as "prose".
a.
% expected-error@+1 {{}} [syntax-error]
fox jumps over.
