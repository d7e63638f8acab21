% An instruction at a landmark with a --scenario that cannot be read: the missing file is the error
% (exit 2), not a translation printed as "not verified: the scenario does not say where".
% humanav-command: translate --scenario no-such-scenario.jsonl --file
% humanav-exit: 2
% expected-error@* {{cannot read the scenario 'no-such-scenario.jsonl'}} [io-error]
Turn left at the gas station.
