% An API key over plain http:// to a host that is not loopback: refused before any connection.
% The proxy variable points at port 9 of this machine, where nothing listens: a request that went
% out anyway would end as [llm-connection-failed] instead, and nothing ever leaves the machine.
% humanav-command: translate --llm http://models.example.invalid/v1 --model test-model --file
% humanav-env: HUMANAV_LLM_API_KEY=sk-golden-not-a-key http_proxy=http://127.0.0.1:9 HTTP_PROXY=http://127.0.0.1:9
% humanav-exit: 2
% expected-error@* {{'models.example.invalid' is not a loopback address, so the API key would cross the network unencrypted; nothing was sent}} [llm-plaintext-key]
Turn left at the next junction, then go straight, then turn right.
