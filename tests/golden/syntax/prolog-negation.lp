% expected-warning@+2 {{'blocked/0' is used but no rule, fact or #external defines it}} [undefined-predicate]
% expected-error@+1 {{'\+' is Prolog negation}} [prolog-syntax]
go :- \+ blocked.
