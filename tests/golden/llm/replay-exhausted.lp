% A transcript with a session record and no exchange: the first request finds nothing.
% humanav-command: translate --llm http://127.0.0.1:8080/v1 --model test-model --replay replay-exhausted.jsonl --file
% expected-error@replay-exhausted.jsonl:1 {{the transcript holds 0 exchange(s) and this run asks for one more}} [llm-replay-exhausted]
Turn left at the next junction, then go straight, then turn right.
