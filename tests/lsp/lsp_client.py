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
