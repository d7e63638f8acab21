% Written for tests, not real model output. clingo's ';' disjunction in a program meant for DLV.
% Real DLV programs mix ';' with 'v' (issue 7, the DLV regression corpus), so the DLV dialect reads
% it as 'v' and 'emit --to dlv' writes 'v': no dialect-mixing for --to dlv.
% humanav-args: --to dlv
% expected-no-diagnostics
step(1).
cross_left(1) ; cross_right(1) :- step(1).
