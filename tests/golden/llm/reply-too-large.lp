% A 50 MB body, refused at the 4 MiB cap; the transcript kept its first KiB only.
% humanav-command: translate --llm http://127.0.0.1:8080/v1 --model test-model --replay reply-too-large.jsonl --file
% expected-error@* {{sent more than 4 MiB; reading stopped there and the reply is refused}} [llm-reply-too-large]
Turn left at the next junction, then go straight, then turn right.
