% A 401 from the server, replayed from its transcript: the key is refused (and never shown).
% humanav-command: translate --llm http://127.0.0.1:8080/v1 --model test-model --replay auth-failed.jsonl --file
% expected-error@* {{refused the request with HTTP 401 Unauthorized: the API key is not accepted; the server says: 'invalid api key'}} [llm-auth-failed]
Turn left at the next junction, then go straight, then turn right.
