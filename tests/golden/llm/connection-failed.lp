% Nothing listened at the address when this transcript was recorded.
% humanav-command: translate --llm http://127.0.0.1:9/v1 --model test-model --replay connection-failed.jsonl --file
% expected-error@* {{refused the connection}} [llm-connection-failed]
Turn left at the next junction, then go straight, then turn right.
