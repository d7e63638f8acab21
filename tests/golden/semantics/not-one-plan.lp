% humanav-command: plan
% humanav-args: --kb not-one-plan.kb.asp --horizon 1 --constraints
% The answer set of this knowledge base holds two maneuvers at junction 1. It is not one plan, and
% plan refuses it instead of printing one of the two as if it were the plan (issue 15, item 6).
% expected-warning@* {{no atoms over signature occur in program}} [solver-warning]
% expected-warning@* {{no atoms over signature occur in program}} [solver-warning]
% expected-warning@* {{no atoms over signature occur in program}} [solver-warning]
% expected-warning@* {{no atoms over signature occur in program}} [solver-warning]
% expected-error@* {{an answer set of the knowledge base is not one plan: junction 1 has}} [not-one-plan]
:- not cross_left(1).
