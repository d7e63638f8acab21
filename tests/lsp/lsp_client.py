"""A scripted Language Server Protocol client for tests and benchmarks: runs `humanav lsp` over
pipes, frames messages, and reads with timeouts (a hung server is a failure, never a hung test)."""
import json
import os
import select
import subprocess
import time


class Server:
    def __init__(self, humanav, args=(), cwd=None):
        self.proc = subprocess.Popen([humanav, "lsp", *args], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, cwd=cwd)
        self.buffer = b""
        self.next_id = 0
        self.notifications = []

    def send_raw(self, data):
        try:
            self.proc.stdin.write(data)
            self.proc.stdin.flush()
        except BrokenPipeError:
            pass

    def send(self, message):
        body = json.dumps(message).encode()
        self.send_raw(b"Content-Length: %d\r\n\r\n" % len(body) + body)

    def request(self, method, params=None, timeout=20):
        self.next_id += 1
        message = {"jsonrpc": "2.0", "id": self.next_id, "method": method}
        if params is not None:
            message["params"] = params
        self.send(message)
        return self.wait(lambda m: m.get("id") == self.next_id and "method" not in m, timeout)

    def notify(self, method, params=None):
        message = {"jsonrpc": "2.0", "method": method}
        if params is not None:
            message["params"] = params
        self.send(message)

    def read_message(self, timeout):
        deadline = time.monotonic() + timeout
        while True:
            header_end = self.buffer.find(b"\r\n\r\n")
            if header_end >= 0:
                headers = self.buffer[:header_end].decode()
                length = int([h for h in headers.split("\r\n") if h.lower().startswith("content-length:")][0].split(":")[1])
                if len(self.buffer) >= header_end + 4 + length:
                    body = self.buffer[header_end + 4:header_end + 4 + length]
                    self.buffer = self.buffer[header_end + 4 + length:]
                    return json.loads(body)
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError("no message from the server within %.1f s" % timeout)
            ready, _, _ = select.select([self.proc.stdout], [], [], left)
            if ready:
                chunk = os.read(self.proc.stdout.fileno(), 1 << 16)
                if not chunk:
                    raise EOFError("the server closed its output")
                self.buffer += chunk

    def wait(self, predicate, timeout=20):
        for i, m in enumerate(self.notifications):
            if predicate(m):
                return self.notifications.pop(i)
        deadline = time.monotonic() + timeout
        while True:
            m = self.read_message(max(0.0, deadline - time.monotonic()))
            if predicate(m):
                return m
            self.notifications.append(m)

    def diagnostics(self, uri, version=None, timeout=20):
        def match(m):
            return (m.get("method") == "textDocument/publishDiagnostics" and m["params"]["uri"] == uri
                    and (version is None or m["params"].get("version") == version))
        return self.wait(match, timeout)["params"]["diagnostics"]

    def initialize(self, options=None):
        reply = self.request("initialize", {"processId": os.getpid(), "rootUri": None, "capabilities": {},
                                            "initializationOptions": options or {}})
        self.notify("initialized", {})
        return reply

    def close(self, timeout=10):
        """Ends the process (closing its input) and returns its exit status."""
        try:
            self.proc.stdin.close()
        except BrokenPipeError:
            pass
        try:
            return self.proc.wait(timeout)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
            raise

    def stderr(self):
        return self.proc.stderr.read().decode(errors="replace")


def main():
    """python3 tests/lsp/lsp_client.py HUMANAV FILE [LINE:COL]: opens FILE in `humanav lsp`, prints
    the diagnostics it publishes (and the hover at LINE:COL, 1-based) as JSON lines, shuts down."""
    import sys
    humanav, path = sys.argv[1], sys.argv[2]
    server = Server(humanav)
    server.initialize({"kb": "auto"})
    uri = "file://" + os.path.abspath(path)
    server.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "languageId": "asp", "version": 1,
                                                             "text": open(path, encoding="utf-8", errors="replace").read()}})
    for diagnostic in server.diagnostics(uri, 1):
        print(json.dumps({k: diagnostic[k] for k in ("range", "severity", "code", "message") if k in diagnostic}))
    if len(sys.argv) > 3:
        line, column = (int(x) for x in sys.argv[3].split(":"))
        hover = server.request("textDocument/hover", {"textDocument": {"uri": uri},
                                                      "position": {"line": line - 1, "character": column - 1}})
        print(json.dumps(hover["result"]))
    server.request("shutdown")
    server.notify("exit")
    sys.exit(server.close())


if __name__ == "__main__":
    main()
