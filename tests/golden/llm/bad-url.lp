% Not an http(s) URL: refused before any request.
% humanav-command: translate --llm ftp://127.0.0.1/v1 --model test-model --file
% humanav-exit: 2
% expected-error@* {{the scheme 'ftp' is not http or https}} [llm-bad-url]
Turn left at the next junction, then go straight, then turn right.
