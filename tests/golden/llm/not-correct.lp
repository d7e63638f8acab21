% A model that writes the order the wrong way round, twice (replies written for tests).
% humanav-command: translate --llm http://127.0.0.1:8080/v1 --model test-model --rounds 2 --replay not-correct.jsonl --file
% expected-error@* {{no round of 2 gave constraints that mean 'left,straight,right'}} [llm-not-correct]
Turn left at the next junction, then go straight, then turn right.
