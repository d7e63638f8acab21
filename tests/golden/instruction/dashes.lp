% Written for tests, not real model output: dashes between clauses (an em dash, an en dash, a
% spaced hyphen) were "unexpected character"; they separate clauses like a comma.
% humanav-command: translate --file
% expected-no-diagnostics
Turn left at the next junction — then go straight – then turn right - then make a u-turn.
