% A transcript recorded with another prompt: the first request differs from it.
% humanav-command: translate --llm http://127.0.0.1:8080/v1 --model test-model --replay replay-mismatch.jsonl --file
% expected-error@replay-mismatch.jsonl:2 {{message 1 (system) differs at character 1}} [llm-replay-mismatch]
Turn left at the next junction, then go straight, then turn right.
