% An instruction at a landmark whose --scenario has an error: the scenario's own diagnostic, at its
% line, and exit 2 (a car must not go on a translation that nobody could verify).
% humanav-command: translate --scenario scenario-broken.jsonl --file
% humanav-exit: 2
% expected-error@* {{'bridge' is not a junction_kind}} [scenario-bad-value]
Turn left at the gas station.
