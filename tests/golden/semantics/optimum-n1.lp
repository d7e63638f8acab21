% humanav-command: solve -n 1
% expected-no-diagnostics
% With -n 1 the optimum is still proven (optN): OPTIMUM FOUND, as clingo --opt-mode=optN 1 says.
{a; b; c}.
:- not a, not b.
#minimize{3,a : a; 1,b : b; 1,c : c}.
