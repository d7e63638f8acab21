% A body cut short of its JSON (its Content-Length says 40 bytes), replayed.
% humanav-command: translate --llm http://127.0.0.1:8080/v1 --model test-model --replay bad-response.jsonl --file
% expected-error@* {{before the document does (a truncated body)}} [llm-bad-response]
Turn left at the next junction, then go straight, then turn right.
