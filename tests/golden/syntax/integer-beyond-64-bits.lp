% Written for tests, not real model output: integers too large even for 64 bits were reported as
% [limit-exceeded] "expected at most 9223372036854775807", a limit of humanav's that hides clingo's
% 32-bit range (clingo 5.4.1 reads the low 32 bits: 0 and 1073741824, silently).
% expected-error@+2 {{the integer 9223372036854775808 is outside clingo's 32-bit integers}} [integer-out-of-range]
% expected-error@+2 {{the integer 1000000000000000000000000000000 is outside clingo's 32-bit integers}} [integer-out-of-range]
:- not cross_left(9223372036854775808).
:- not cross_right(1000000000000000000000000000000).
