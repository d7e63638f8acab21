% A transcript whose second and third lines are no records.
% humanav-command: translate --llm http://127.0.0.1:8080/v1 --model test-model --replay transcript-invalid.jsonl --file
% expected-error@transcript-invalid.jsonl:2 {{not a transcript record: the line is not a JSON object}} [llm-transcript-invalid]
% expected-error@transcript-invalid.jsonl:3 {{not a transcript record: unknown type 'chat'}} [llm-transcript-invalid]
Turn left at the next junction, then go straight, then turn right.
