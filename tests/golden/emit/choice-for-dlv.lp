% humanav-command: emit --to dlv
% humanav-args: --from clingo
% expected-no-diagnostics
% Classic DLV has no choice rules: each element becomes a disjunction with a fresh complement
% atom, and the bounds become #count constraints (DLV then needs -filter=p,q, which emit says on stderr).
p(1..3).
1 {q(X) : p(X)} 2.
