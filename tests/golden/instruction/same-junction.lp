% Two maneuvers at one junction cannot be driven: refused with the reason, never a guessed plan.
% humanav-command: translate --file
% expected-error@+1 {{refused: two maneuvers at the same junction: 'go straight' and 'turn left'}} [instruction-refused]
go straight and turn left at the same junction
