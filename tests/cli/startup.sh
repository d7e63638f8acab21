#!/usr/bin/env bash
# What a run that never asks a model loads: libcurl (and its ~30 dependencies: OpenSSL, nghttp2,
# LDAP, Kerberos...) is loaded on the first request only (llm/CurlLibrary.h), since relocating them
# cost a quarter of a `verify` (docs/PERFORMANCE.md, issue 8). translate --llm still reaches it.
source "$(dirname "$0")/lib.sh"
ID1="$(dirname "$0")/../../examples/paper/ID1.dl"

if command -v ldd >/dev/null 2>&1; then
  ldd "$HUMANAV" >"$WORK/ldd" 2>&1
  expect_lacks "$WORK/ldd" "libcurl"
else
  echo "startup: ldd is not installed; the link check is skipped"
fi

# The loader's own list of the objects it opened (LD_DEBUG=files, on stderr), in the command and in
# its supervised child.
LD_DEBUG=files "$HUMANAV" verify --constraints "$ID1" --expect left,straight,right >"$WORK/out" 2>"$WORK/loaded"
expect_contains "$WORK/loaded" "file=libclingo"  # the list is really there
expect_lacks "$WORK/loaded" "file=libcurl"

# translate --llm loads it when it asks: a refused connection is libcurl's report, not a library
# that could not be loaded.
if have_python; then
  port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1]); s.close()')
  HUMANAV_LLM_API_KEY=k expect_exit 1 "$HUMANAV" translate "turn left" --llm "http://127.0.0.1:$port/v1" --model m
  expect_contains "$WORK/err" "refused the connection"
  expect_contains "$WORK/err" "[llm-connection-failed]"
  expect_lacks "$WORK/err" "could not be loaded"
fi
finish
