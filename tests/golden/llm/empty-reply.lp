% A chat completion with no text (cut at the token limit), replayed.
% humanav-command: translate --llm http://127.0.0.1:8080/v1 --model test-model --replay empty-reply.jsonl --file
% expected-error@* {{sent an empty reply (finish_reason: 'length')}} [llm-empty-reply]
Turn left at the next junction, then go straight, then turn right.
