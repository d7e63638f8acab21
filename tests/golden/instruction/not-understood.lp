% An instruction with a misspelt word: the word is underlined, with what was expected.
% (Lines starting with '%' are comments in an instruction file.)
% humanav-command: translate --file
% expected-error@+1 {{not understood: 'lfet'; expected 'left', 'right' or 'around' after 'turn'}} [instruction-syntax]
turn lfet at the next junction, then go straight
