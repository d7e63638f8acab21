% humanav-command: solve
% INT_MIN / -1 on variables raises SIGFPE inside libclingo 5.4.1 (the clingo binary dies with
% exit 136); the supervised child dies, the user-facing process reports it and exits 1.
% expected-error@* {{the solver stopped with SIGFPE (arithmetic exception)}} [solver-crashed]
% humanav-exit: 1
p(-2147483648). q(-1).
r(Z) :- p(X), q(Y), Z = X / Y.
