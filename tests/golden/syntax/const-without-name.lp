% Written for tests, not real model output: '#const = 3.' said "expected 'v', 'is' or an
% identifier" ('v' and 'is' are identifiers here, not something else to write).
% expected-error@+1 {{unexpected '=', expected an identifier}} [syntax-error]
#const = 3.
p.
