% A server slower than --request-timeout 1, replayed (the replay does not wait).
% humanav-command: translate --llm http://127.0.0.1:8080/v1 --model test-model --request-timeout 1 --replay timeout.jsonl --file
% expected-error@* {{did not finish its reply within 1 s}} [llm-timeout]
Turn left at the next junction, then go straight, then turn right.
