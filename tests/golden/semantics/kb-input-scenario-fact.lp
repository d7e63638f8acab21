% humanav-command: plan
% humanav-args: --horizon 2 --constraints
% An LLM reply that asserts what the sensors see: the car would plan for a roundabout nobody
% reported. Facts about the road come from --scenario or drive's events.
% expected-error@+1 {{the constraints state a fact about the road, 'sensed/2', that only the scenario reports}} [kb-input-defined]
sensed(2, roundabout).
% expected-error@+1 {{'blocked/2', that only the scenario reports}} [kb-input-defined]
-blocked(1, straight).
:- not cross_left(1).
