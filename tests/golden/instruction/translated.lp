% The paper's ID1, translated and verified: nothing to report.
% humanav-command: translate --file
% expected-no-diagnostics
Turn left at the next junction, then go straight, then turn right.
