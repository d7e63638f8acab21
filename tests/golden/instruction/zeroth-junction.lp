% Junctions are counted from 1 (the next one ahead).
% humanav-command: translate --file
% expected-error@+1 {{refused: there is no zeroth junction}} [instruction-refused]
turn left at the zeroth junction
