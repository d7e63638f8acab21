% --from auto, a .lp file: clingo would refuse it ('lexer error, unexpected <EOF>': the '%*' below
% opens a block comment that never closes); humanav reads the '%*' as DLV does, a line comment,
% and says so at the '%*'. The .sol sidecar is checked against clingo solving humanav's emitted
% program; the fix-it ('%') gives the original the same answer sets under clingo.
% expected-warning@+2 {{in clingo '%*' opens a block comment, and this one is never closed}} [percent-star-line-comment]
p.
q :- p. %* the rest of this line is a comment in DLV
r :- q.
