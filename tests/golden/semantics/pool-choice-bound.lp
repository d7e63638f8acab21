% expected-no-diagnostics
% Pools as choice bounds and inside choice elements.
% The .sol sidecar is what the clingo binary finds on this file itself.
(0;1) { a; b } (1;2).
{ d((1;2)) } = 1.
