% A 404 from the server (no such model), replayed: not retried, the server's message quoted.
% humanav-command: translate --llm http://127.0.0.1:8080/v1 --model test-model --replay server-error.jsonl --file
% expected-error@* {{answered HTTP 404 Not Found; the server says: 'model not found'}} [llm-server-error]
Turn left at the next junction, then go straight, then turn right.
