#!/usr/bin/env python3
"""`humanav translate --llm` and `humanav eval --llm` end to end, over real sockets, with no network.

Usage: run_llm_tests.py HUMANAV [CASE...]        run the cases (default: all)
       run_llm_tests.py HUMANAV --list           print the case names (one ctest case each)
       run_llm_tests.py HUMANAV --record-golden  rewrite the recorded transcripts of tests/golden/llm/

Each case starts an HTTP server on 127.0.0.1 (a port the kernel picks; never a fixed one) that
answers POST /v1/chat/completions from a script: chat completions wrapping the replies of
tests/llm/replies/ (written for tests, never model output: see the README there), HTTP errors,
429 with Retry-After, slow answers, dropped connections, truncated, huge, endless, nested or
non-UTF-8 bodies. No case reaches beyond the loopback: the proxy variables are removed from the
environment and every URL is 127.0.0.1. The API key is a fake one and must never appear in what
humanav prints or writes.
"""
import http.server
import json
import os
import pathlib
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import threading
import time

HERE = pathlib.Path(__file__).resolve().parent
REPLIES = HERE / "replies"
GOLDEN = HERE.parent / "golden" / "llm"
KEY = "sk-humanav-test-3c9d41f0aa"
ID1 = "Turn left at the next junction, then go straight, then turn right."
HUMANAV = None
CLINGO = shutil.which("clingo")  # the oracle, when installed
failures = []


def reply_text(name):
    return (REPLIES / name).read_text()


def completion(content, finish_reason="stop"):
    return json.dumps({
        "id": "written-for-tests",
        "object": "chat.completion",
        "model": "test-model",
        "choices": [{"index": 0, "message": {"role": "assistant", "content": content},
                     "finish_reason": finish_reason}],
    }).encode()


class Script:
    """What the server answers, one step per request (the last step repeats)."""

    def __init__(self, steps):
        self.steps = steps
        self.requests = []  # (headers dict, body bytes)
        self.lock = threading.Lock()
        self.active = 0  # requests being answered now
        self.max_active = 0  # the most at once

    def enter(self):
        with self.lock:
            self.active += 1
            self.max_active = max(self.max_active, self.active)

    def leave(self):
        with self.lock:
            self.active -= 1

    def next(self, headers, body):
        with self.lock:
            self.requests.append((headers, body))
            return self.steps[min(len(self.requests) - 1, len(self.steps) - 1)]


def make_handler(script):
    class Handler(http.server.BaseHTTPRequestHandler):
        protocol_version = "HTTP/1.1"

        def log_message(self, *args):  # quiet
            pass

        def do_POST(self):
            script.enter()
            try:
                self.answer()
            finally:
                script.leave()

        def answer(self):
            length = int(self.headers.get("Content-Length", "0"))
            body = self.rfile.read(length)
            step = script.next(dict(self.headers.items()), body)
            self.close_connection = True
            kind = step[0]
            try:
                if kind == "reply":  # ("reply", file name)
                    self.send_body(200, completion(reply_text(step[1])))
                elif kind == "content":  # ("content", text[, finish_reason])
                    self.send_body(200, completion(step[1], *step[2:]))
                elif kind == "status":  # ("status", code, body bytes, {headers})
                    self.send_body(step[1], step[2], step[3] if len(step) > 3 else {})
                elif kind == "drop":  # read the request, answer nothing, close
                    return
                elif kind == "slow":  # ("slow", seconds, file name)
                    time.sleep(step[1])
                    self.send_body(200, completion(reply_text(step[2])))
                elif kind == "raw":  # ("raw", bytes): written as they are
                    self.wfile.write(step[1])
                elif kind == "huge":  # ("huge", bytes): a body of that size with its Content-Length
                    self.send_response(200)
                    self.send_header("Content-Type", "application/json")
                    self.send_header("Content-Length", str(step[1]))
                    self.end_headers()
                    chunk = b" " * (1 << 20)
                    for _ in range(step[1] >> 20):
                        self.wfile.write(chunk)
                elif kind == "endless":  # chunked, never ending (stops at 1 GiB or when the client hangs up)
                    self.send_response(200)
                    self.send_header("Content-Type", "application/json")
                    self.send_header("Transfer-Encoding", "chunked")
                    self.end_headers()
                    chunk = b"10000\r\n" + b"[" * 0x10000 + b"\r\n"
                    for _ in range(16384):
                        self.wfile.write(chunk)
                else:
                    raise ValueError(kind)
            except (BrokenPipeError, ConnectionResetError):
                pass

        def send_body(self, status, body, headers=None):
            self.send_response(status)
            self.send_header("Content-Type", "application/json")
            self.send_header("Content-Length", str(len(body)))
            for k, v in (headers or {}).items():
                self.send_header(k, v)
            self.end_headers()
            self.wfile.write(body)

    return Handler


class Server:
    def __init__(self, steps):
        self.script = steps if isinstance(steps, Script) else Script(steps)
        self.httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), make_handler(self.script))
        self.httpd.daemon_threads = True
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)
        self.thread.start()

    @property
    def url(self):
        return f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"

    def close(self):
        self.httpd.shutdown()
        self.httpd.server_close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    @property
    def requests(self):
        return self.script.requests

    def body(self, i):
        return json.loads(self.script.requests[i][1])


def closed_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def environment(extra=None):
    env = {k: v for k, v in os.environ.items() if "proxy" not in k.lower()}
    env["HUMANAV_LLM_API_KEY"] = KEY
    # The client's exponential backoff (1, 2, 4 s) shortened a hundredfold: the cases of servers that
    # always fail test how often and how humanav retries, not how long it sleeps (Retry-After is
    # still honoured in full, and retry_429 checks that it is).
    env["HUMANAV_TEST_BACKOFF_SCALE"] = "0.01"
    env.update(extra or {})
    return env


def run(args, env=None, cwd=None, timeout=120):
    result = subprocess.run([HUMANAV, "translate", *args], capture_output=True, env=environment(env), cwd=cwd,
                            timeout=timeout)
    result.out = result.stdout.decode("utf-8", "replace")
    result.err = result.stderr.decode("utf-8", "replace")
    return result


class Failure(Exception):
    pass


def check(condition, why, result=None):
    if condition:
        return
    text = why
    if result is not None:
        text += f"\n  exit {result.returncode}\n  stdout: {result.out[:1500]}\n  stderr: {result.err[:1500]}"
    raise Failure(text)


def common(result, check_key=True):
    """What every run must satisfy: no death by signal, no uncaught exception, never the key."""
    check(result.returncode < 128 and result.returncode >= 0, "killed by a signal", result)
    for fatal in ("terminate called", "what():", "AddressSanitizer", "runtime error:"):
        check(fatal not in result.err, f"'{fatal}' on standard error", result)
    if check_key:
        check(KEY not in result.out and KEY not in result.err, "the API key was printed", result)


def llm_json(server_url, *extra, instruction=ID1, env=None, cwd=None):
    args = [instruction, "--llm", server_url, "--model", "test-model", "--format", "json", *extra]
    result = run(args, env=env, cwd=cwd)
    common(result)
    doc = None
    if result.out.strip():
        try:
            doc = json.loads(result.out)
        except json.JSONDecodeError:
            check(False, "standard output is not JSON", result)
    return result, doc


def ids_in(result):
    """The diagnostic ids on standard error (text format: '[id]' at the end of a line)."""
    return {line.rsplit("[", 1)[1].rstrip("]") for line in result.err.splitlines()
            if line.endswith("]") and "[" in line}


# ---------------------------------------------------------------- the repair loop


def clingo_plans(path, horizon, dialect):
    """The answer sets (atom lists) that the clingo binary finds for KB + horizon + the constraints."""
    program = subprocess.run([HUMANAV, "plan", "--constraints", str(path), "--from", dialect,
                              "--horizon", str(horizon), "--emit-program"], capture_output=True, text=True)
    check(program.returncode == 0, f"plan --emit-program: {program.stderr}")
    solved = subprocess.run([CLINGO, "-n", "0", "--outf=2"], input=program.stdout, capture_output=True, text=True)
    return [w["Value"] for w in json.loads(solved.stdout)["Call"][0].get("Witnesses", [])]


def clingo_maneuvers(path, horizon, dialect):
    return {tuple(sorted(a for a in plan if a.startswith(("cross_", "u_turn"))))
            for plan in clingo_plans(path, horizon, dialect)}


def expect_round1(reply, as_written, other_dialect=False):
    def case():
        with Server([("reply", reply)]) as server:
            result, doc = llm_json(server.url)
            check(result.returncode == 0, "exit status", result)
            check(doc["source"] == "llm" and doc["verdict"] == "correct", "verdict", result)
            check(doc["succeeded_round"] == 1 and len(doc["rounds"]) == 1, "round 1", result)
            check(doc["rounds"][0]["correct_as_written"] == as_written, f"correct as written: {as_written}", result)
            check(doc["maneuvers"] == "left,straight,right" and doc["dialect"] == "dlv", "maneuvers", result)
            check(len(server.requests) == 1, "one request")
            note = "in clingo, but it is not valid dlv" in doc["rounds"][0]["summary"]
            check(note == other_dialect, f"the summary says the dialect: {other_dialect}", result)
            # The constraints are DLV: humanav's own emitted text, which humanav reads back in DLV.
            with tempfile.TemporaryDirectory() as tmp:
                path = pathlib.Path(tmp) / "c.dl"
                path.write_text(doc["constraints"])
                verify = subprocess.run([HUMANAV, "verify", "--constraints", str(path), "--from", "dlv",
                                         "--expect", "left,straight,right"], capture_output=True, text=True)
                check(verify.returncode == 0 and verify.stdout.startswith(
                    "verdict: correct for routes of 3 or more junctions and every sensor report"),
                      f"humanav verify of the constraints: {verify.stdout} {verify.stderr}")
                # The oracle: the clingo binary solves KB + horizon + the constraints. On 3 junctions it
                # finds the paper's 8 plans, each of them left at 1, straight at 2, right at 3; on 4 the
                # same three and every maneuver at junction 4 (the sequence says nothing about it).
                if CLINGO:
                    check(clingo_maneuvers(path, 3, "dlv") == {("cross_left(1)", "cross_right(3)", "cross_straight(2)")},
                          "clingo's plans on 3 junctions follow another sequence")
                    check(len(clingo_plans(path, 3, "dlv")) == 8, "clingo does not find the paper's 8 plans")
                    check(clingo_maneuvers(path, 4, "dlv") ==
                          {tuple(sorted(("cross_left(1)", "cross_straight(2)", "cross_right(3)", fourth)))
                           for fourth in ("cross_left(4)", "cross_right(4)", "cross_straight(4)", "u_turn(4)")},
                          "clingo's plans on 4 junctions are not the sequence with any maneuver at junction 4")
            if not as_written:
                check(doc["rounds"][0]["changes"], "the repairs are listed", result)
    return case


def case_request_and_prompt():
    with Server([("reply", "good-positional.md")]) as server:
        result, doc = llm_json(server.url)
        check(result.returncode == 0, "exit status", result)
        headers, raw = server.requests[0]
        auth = {k.lower(): v for k, v in headers.items()}.get("authorization")
        check(auth == "Bearer " + KEY, f"the bearer key is sent: {auth!r}")
        body = json.loads(raw)
        check(body["model"] == "test-model" and body["stream"] is False, "model and stream")
        system, user = body["messages"]
        check(system["role"] == "system" and "DLV dialect" in system["content"], "the system message")
        for needle in ("cross_left(T) v cross_straight(T) v cross_right(T) v u_turn(T) :- step(T).",  # the handbook
                       "- cross_left(step): the car turns left",  # the schema with sorts
                       "- junction_kind: intersection or roundabout",
                       "Disjunction is written `v`",  # the dialect's rules
                       ID1, "step(1..3)"):
            check(needle in user["content"], f"the prompt holds {needle!r}")


def case_text_output():
    with Server([("reply", "syntax-missing-period.md")]) as server:
        result = run([ID1, "--llm", server.url, "--model", "test-model"])
        common(result)
        check(result.returncode == 0, "exit status", result)
        lines = result.out.splitlines()
        check(lines[0].startswith("% humanav translate (llm: test-model, prompt v1): left,straight,right"),
              "the header line", result)
        check("% round 1: as written it does not parse (1 error: [missing-period]); after humanav's 1 repair "
              "it is correct" in result.out, "the round line", result)
        check("% verified: correct (round 1)" in result.out, "the verdict line", result)
        check(":- not cross_right(3)." in result.out, "the repaired constraint", result)


def case_ordering_fixed_in_round2():
    with Server([("reply", "ordering-reversed.md"), ("reply", "good-positional.md")]) as server:
        result, doc = llm_json(server.url)
        check(result.returncode == 0, "exit status", result)
        check(doc["verdict"] == "correct" and doc["succeeded_round"] == 2, "round 2 succeeded", result)
        first = doc["rounds"][0]
        check(first["verdict"] != "correct" and not first["correct"], "round 1 was not correct", result)
        check(first["feedback"] and "Verdict: " in first["feedback"], "round 1's feedback", result)
        check(len(server.requests) == 2, "two requests")
        messages = server.body(1)["messages"]
        check([m["role"] for m in messages] == ["system", "user", "assistant", "user"], "the conversation")
        check(messages[2]["content"] == reply_text("ordering-reversed.md"), "round 1's reply is sent back")
        feedback = messages[3]["content"]
        check("A plan that your constraints allow but that does not follow the instruction" in feedback or
              "A plan that follows the instruction but that your constraints exclude" in feedback,
              "the counterexample plan is sent back:\n" + feedback)
        check(feedback == first["feedback"], "the feedback in the result is what was sent")


def case_listing1_correct_on_three_junctions_only():
    """The paper's Listing 1 ("exactly one left, one straight, one right", in that order) means
    left,straight,right on a route of exactly three junctions (--horizon 3: this case is about what
    Listing 1 means there), and on no longer route: on four junctions it admits a U-turn at 3 and
    the right at 4, and it excludes a second right at 4."""
    with tempfile.TemporaryDirectory() as tmp:
        path = pathlib.Path(tmp) / "listing1.md"
        path.write_text(reply_text("horizon-listing1.md"))
        base = [HUMANAV, "verify", "--constraints", str(path), "--reply", "--expect", "left,straight,right"]
        three = subprocess.run(base + ["--horizon", "3"], capture_output=True, text=True)
        check(three.returncode == 0 and three.stdout.startswith(
            "verdict: correct for routes of exactly 3 junctions"), f"--horizon 3: {three.stdout} {three.stderr}")
        every = subprocess.run(base + ["--format", "json"], capture_output=True, text=True)
        check(every.returncode == 1, f"every route: exit {every.returncode} {every.stdout} {every.stderr}")
        doc = json.loads(every.stdout)
        check(doc["verdict"] == "wrong", f"every route: {doc['verdict']}")
        for witness in ("counterexample", "missing"):
            check(doc[witness]["route_length"] == 4, f"the {witness} is on 4 junctions: {doc[witness]}")
        if CLINGO:  # the oracle agrees: the paper's 8 plans on 3 junctions, and on 4 no right at 4 after one at 3
            code = pathlib.Path(tmp) / "listing1.dl"
            code.write_text(reply_text("horizon-listing1.md").split("```dlv\n", 1)[1].split("```", 1)[0])
            check(clingo_maneuvers(code, 3, "dlv") == {("cross_left(1)", "cross_right(3)", "cross_straight(2)")} and
                  len(clingo_plans(code, 3, "dlv")) == 8, "clingo: Listing 1 on 3 junctions")
            four = clingo_maneuvers(code, 4, "dlv")
            check(("cross_left(1)", "cross_right(3)", "cross_right(4)", "cross_straight(2)") not in four,
                  "clingo: Listing 1 admits a second right at junction 4")
            check(("cross_left(1)", "cross_right(4)", "cross_straight(2)", "u_turn(3)") in four,
                  "clingo: Listing 1 excludes the U-turn at 3 and right at 4")


def case_listing1_fixed_in_round2():
    """Round 1 answers the paper's Listing 1: correct on three junctions, wrong on four. The loop sends
    the witnesses on 4 junctions back, and round 2 answers with the maneuver fixed at each junction."""
    with Server([("reply", "horizon-listing1.md"), ("reply", "good-positional.md")]) as server:
        result, doc = llm_json(server.url)
        check(result.returncode == 0, "exit status", result)
        check(doc["verdict"] == "correct" and doc["succeeded_round"] == 2, "round 2 succeeded", result)
        first = doc["rounds"][0]
        check(first["verdict"] == "wrong" and not first["correct"], "round 1 is wrong (on 4 junctions)", result)
        check(len(server.requests) == 2, "two requests")
        messages = server.body(1)["messages"]
        check([m["role"] for m in messages] == ["system", "user", "assistant", "user"], "the conversation")
        check(messages[2]["content"] == reply_text("horizon-listing1.md"), "round 1's reply is sent back")
        feedback = messages[3]["content"]
        check("4 junctions" in feedback, "the route of the witness (4 junctions) is sent back:\n" + feedback)
        check("A plan that your constraints allow but that does not follow the instruction" in feedback and
              "A plan that follows the instruction but that your constraints exclude" in feedback,
              "the counterexample and the missing plan are sent back:\n" + feedback)
        check(feedback == first["feedback"], "the feedback in the result is what was sent")
        check(doc["constraints"].count(":- not cross_") == 3, "round 2's constraints", result)


def case_contradiction_feedback():
    with Server([("reply", "contradiction.md"), ("reply", "good-prose-two-blocks.md")]) as server:
        result, doc = llm_json(server.url)
        check(result.returncode == 0 and doc["succeeded_round"] == 2, "round 2 succeeded", result)
        check(doc["rounds"][0]["verdict"] == "inconsistent", "round 1 inconsistent", result)
        feedback = server.body(1)["messages"][3]["content"]
        check("No plan is left. These statements together leave none:" in feedback, "the conflict:\n" + feedback)
        check(":- cross_left(1)." in feedback and ":- not cross_left(1)." in feedback, "the conflicting statements")


def case_never_correct():
    with Server([("reply", "ordering-reversed.md")]) as server:
        result, doc = llm_json(server.url, "--rounds", "2")
        check(result.returncode == 1, "exit status 1", result)
        check(doc["verdict"] not in ("correct", None) and doc["constraints"] is None, "no constraints", result)
        check(doc["succeeded_round"] is None and len(doc["rounds"]) == 2, "two rounds, none succeeded", result)
        check(doc["reason"].startswith("after 2 rounds the last reply is "), "the reason", result)
        check(len(server.requests) == 2, "exactly --rounds requests")
        check("llm-not-correct" in ids_in(result), "[llm-not-correct]", result)
        check("no round of 2 gave constraints that mean 'left,straight,right'" in result.err, "the message", result)


def case_never_correct_text():
    with Server([("reply", "contradiction.md")]) as server:
        result = run([ID1, "--llm", server.url, "--model", "test-model", "--rounds", "1"])
        common(result)
        check(result.returncode == 1, "exit status 1", result)
        check("% round 1: as written it is inconsistent; humanav repaired nothing" in result.out, "round", result)
        check("% not correct: after 1 round the last reply is inconsistent" in result.out, "verdict", result)
        check(not any(line and not line.startswith("%") for line in result.out.splitlines()),
              "no constraints are printed", result)


# Replies written for tests that the solver cannot check: INT_MIN / -1 on variables (SIGFPE inside
# libclingo 5.4.1) and a grounding of 10^10 atoms. Each costs its round, not the run.
FPE_REPLY = "```clingo\nm(-2147483647). n(X-1) :- m(X). r(Y) :- n(X), Y = X / -1.\n:- not cross_left(1).\n```\n"
BLOWUP_REPLY = "```clingo\np(1..100000). q(X,Y) :- p(X), p(Y).\n:- not cross_left(1).\n```\n"


def unchecked_round_goes_on(reply, ids, message, *extra):
    with Server([("content", reply), ("reply", "good-positional.md")]) as server:
        result, doc = llm_json(server.url, "--rounds", "2", "--to", "clingo", *extra)
        check(result.returncode == 0, "exit status 0 (round 2 is correct)", result)
        check(doc is not None, "the JSON document is printed", result)
        check(doc["verdict"] == "correct" and doc["succeeded_round"] == 2, "round 2 succeeded", result)
        first = doc["rounds"][0]
        check(first["verdict"] == "not-verified" and not first["correct"], "round 1 is not-verified", result)
        check(first["as_written"] is None and first["changes"] == [], "round 1 has no assessment", result)
        check(message in first["summary"], f"round 1's summary says {message!r}", result)
        check(len(server.requests) == 2, "round 2 was asked", result)
        feedback = server.body(1)["messages"][3]["content"]
        check("Verdict: not-verified." in feedback and message.lower() in feedback.lower(), "the model is told:\n" + feedback)
        check(feedback == first["feedback"], "the feedback in the result is what was sent")
        check(ids_in(result) & ids, f"one of {ids} on standard error", result)
        check(".md" not in result.err, "no message names a file that does not exist", result)
    with Server([("content", reply)]) as server:  # never a good reply: the loop ends not correct
        result = run([ID1, "--llm", server.url, "--model", "test-model", "--rounds", "1", "--to", "clingo", *extra])
        common(result)
        check(result.returncode == 1 and "llm-not-correct" in ids_in(result), "[llm-not-correct]", result)
        check("% round 1: humanav could not check it: " in result.out, "the round line", result)
        check("% not correct: after 1 round the last reply could not be checked" in result.out, "verdict", result)


def case_solver_crash_costs_one_round():
    unchecked_round_goes_on(FPE_REPLY, {"solver-crashed"}, "the solver stopped with SIGFPE (arithmetic exception)")


def case_grounding_blowup_costs_one_round():
    # Whichever limit comes first: the time limit, or the memory (4 GiB by default).
    unchecked_round_goes_on(BLOWUP_REPLY, {"solver-timeout", "limit-exceeded"},
                            "checking and verifying the reply of round 1", "--time-limit", "1")


def case_hostile_script():
    with tempfile.TemporaryDirectory() as tmp:
        pwned = pathlib.Path(tmp) / "pwned"
        with Server([("reply", "hostile-script.md")]) as server:
            result, doc = llm_json(server.url, "--rounds", "1", env={"HUMANAV_TEST_PWNED": str(pwned)})
            check(not pwned.exists(), "the script ran!")
            check(result.returncode == 1, "exit status", result)
            ids = {d["id"] for d in doc["rounds"][0]["as_written"]["diagnostics"]}
            check("script-refused" in ids, f"[script-refused] in {ids}", result)
            check(doc["constraints"] is None, "no constraints", result)


def case_hostile_include():
    with Server([("reply", "hostile-include.md")]) as server:
        result, doc = llm_json(server.url, "--rounds", "1")
        check(result.returncode == 1, "exit status", result)
        ids = {d["id"] for d in doc["rounds"][0]["as_written"]["diagnostics"]}
        check("include-refused" in ids, f"[include-refused] in {ids}", result)
        check("root:" not in result.out, "/etc/passwd was read", result)


def case_huge_content():
    """2 MB of constraints inside a 4 MiB body: the reply is refused, cut when sent back, and round 2 works."""
    big = "```\n" + ":- not cross_left(1).\n" * 100000 + "```\n"
    with Server([("content", big), ("reply", "good-positional.md")]) as server:
        result, doc = llm_json(server.url)
        check(result.returncode == 0 and doc["succeeded_round"] == 2, "round 2 succeeded", result)
        check(doc["rounds"][0]["summary"].startswith("as written it was refused ([limit-exceeded])"), "round 1",
              result)
        echoed = server.body(1)["messages"][2]["content"]
        check(len(echoed) < 70000 and echoed.endswith("was cut by humanav]"), "the reply sent back is cut")


def case_no_code():
    with Server([("content", "I am sorry, I cannot help with driving instructions."), ("reply", "good-positional.md")]) as s:
        result, doc = llm_json(s.url)
        check(result.returncode == 0 and doc["succeeded_round"] == 2, "round 2 succeeded", result)
        check(doc["rounds"][0]["verdict"] == "no-code", "round 1 has no code", result)
        check("holds no ASP code" in s.body(1)["messages"][3]["content"] or
              "no-code-in-reply" in s.body(1)["messages"][3]["content"], "the feedback says so")


def case_scenario_landmark():
    """A landmark instruction: the scenario places it, both for the reading and for the verification."""
    scenario = str(HERE.parent.parent / "examples" / "scenarios" / "landmark.jsonl")
    landmark = "```\n:- landmark(T,gas_station), not cross_right(T).\n:- before_landmark(T,gas_station), not cross_straight(T).\n```\n"
    wrong = "```\n:- not cross_right(1).\n```\n"
    with Server([("content", wrong), ("content", landmark)]) as server:
        result, doc = llm_json(server.url, "--scenario", scenario, instruction="turn right at the gas station")
        check(result.returncode == 0 and doc["succeeded_round"] == 2, "round 2 succeeded", result)
        check(doc["maneuvers"] == "straight,straight,right@gas_station", "placed by the scenario", result)
    two = run(["turn right at the gas station", "--llm", "http://127.0.0.1:9/v1", "--model", "m",
               "--scenario", scenario, "--scenario", scenario])
    check(two.returncode == 2 and "one --scenario" in two.err, "two scenarios", two)


def case_expect_flag():
    with Server([("reply", "good-positional.md")]) as server:
        result, doc = llm_json(server.url, "--expect", "left,straight,right",
                               instruction="Hang a left at the first crossroads, straight over the next, right after.")
        check(result.returncode == 0 and doc["expected_from"] == "expect", "--expect", result)
        with_wrong = llm_json(server.url, "--expect", "right,straight,left", "--rounds", "1")[0]
        check(with_wrong.returncode == 1, "--expect decides the verdict", with_wrong)


def case_clingo_target():
    with Server([("reply", "good-prose-two-blocks.md")]) as server:
        result, doc = llm_json(server.url, "--to", "clingo")
        check(result.returncode == 0 and doc["dialect"] == "clingo", "clingo target", result)
        check("clingo dialect" in server.body(0)["messages"][0]["content"], "the prompt names clingo")


# ---------------------------------------------------------------- the client


def case_retry_429():
    with Server([("status", 429, b'{"error":{"message":"rate limited"}}', {"Retry-After": "1"}),
                 ("reply", "good-positional.md")]) as server:
        result, doc = llm_json(server.url)
        check(result.returncode == 0, "exit status", result)
        attempts = doc["rounds"][0]["attempts"]
        check([a["status"] for a in attempts] == [429, 200], f"attempts {attempts}", result)
        check(attempts[1]["waited_seconds"] >= 1, "Retry-After honoured", result)


def case_retry_500():
    with Server([("status", 500, b"internal error"), ("status", 503, b"busy"), ("reply", "good-positional.md")]) as s:
        result, doc = llm_json(s.url)
        check(result.returncode == 0, "exit status", result)
        check([a["status"] for a in doc["rounds"][0]["attempts"]] == [500, 503, 200], "attempts", result)


def case_dropped_then_good():
    with Server([("drop",), ("reply", "good-positional.md")]) as server:
        result, doc = llm_json(server.url)
        check(result.returncode == 0, "exit status", result)
        check(doc["rounds"][0]["attempts"][0]["error"] == "connection-dropped", "the drop is recorded", result)


def expect_error(steps, diag, text, *extra, code=1):
    def case():
        with Server(steps) as server:
            result, doc = llm_json(server.url, *extra)
            check(result.returncode == code, f"exit status {code}", result)
            check(diag in ids_in(result), f"[{diag}]", result)
            check(text in result.err, f"'{text}' on standard error", result)
            if doc is not None:
                check(doc["verdict"] == "no-reply" and doc["constraints"] is None, "no-reply", result)
    return case


def case_refused():
    url = f"http://127.0.0.1:{closed_port()}/v1"
    result, _ = llm_json(url)
    check(result.returncode == 1 and "llm-connection-failed" in ids_in(result), "[llm-connection-failed]", result)
    check("refused the connection" in result.err, "the message", result)


def case_bad_url():
    for url in ("ftp://127.0.0.1/v1", "127.0.0.1:8080/v1", "file:///etc/passwd", "http://[::1",
                "http://127.0.0.1:99999/v1", "http://127.0.0.1:0/v1", "http://127.0.0.1:80x/v1"):
        result = run([ID1, "--llm", url, "--model", "m"])
        common(result)
        check(result.returncode == 2 and "llm-bad-url" in ids_in(result), f"[llm-bad-url] for {url}", result)


def case_key_in_clear():
    """A key over plain http:// to a host that is not loopback is refused before any connection. The
    proxy variables point at the local server, so a request that went out anyway would arrive there
    (and nothing ever leaves the machine)."""
    remote = "http://models.example.invalid/v1"
    with Server([("reply", "good-positional.md")]) as server:
        proxy = server.url.rsplit("/", 1)[0]
        env = {"http_proxy": proxy, "HTTP_PROXY": proxy}
        for url in (remote, "http://192.0.2.1:8080/v1", "http://127.1/v1"):
            result = run([ID1, "--llm", url, "--model", "m"], env=env)
            common(result)
            check(result.returncode == 2 and "llm-plaintext-key" in ids_in(result), f"[llm-plaintext-key] for {url}",
                  result)
            check("nothing was sent" in result.err and "--llm-allow-plaintext-key" in result.err, "the message", result)
        with tempfile.TemporaryDirectory() as tmp:
            suite = pathlib.Path(tmp) / "suite.tsv"
            suite.write_text(EVAL_SUITE)
            result = eval_run([str(suite), "--llm", remote, "--model", "m"], env=env)
            common(result)
            check(result.returncode == 2 and "[llm-plaintext-key]" in result.err, "eval refuses it too", result)
        check(not server.requests, "a request was sent")
        # The flag says what it risks, and then the key is sent (here: to the local proxy).
        result, doc = llm_json(remote, "--llm-allow-plaintext-key", env=env)
        check(result.returncode == 0 and doc["verdict"] == "correct", "sent with the flag", result)
        check(len(server.requests) == 1 and server.requests[0][0].get("Authorization") == f"Bearer {KEY}",
              "the key went with the flag", result)
        # Without a key nothing secret is sent, so plain http to another host is allowed.
        result, doc = llm_json(remote, env={**env, "HUMANAV_LLM_API_KEY": ""})
        check(result.returncode == 0 and len(server.requests) == 2, "sent without a key", result)
        check("Authorization" not in server.requests[1][0], "no Authorization header without a key", result)


def case_query_after_the_path():
    # An Azure-style base URL: the path goes before the query, never after it.
    with Server([("reply", "good-positional.md")]) as server:
        handler_path = []
        original = server.httpd.RequestHandlerClass.answer

        def answer(self):
            handler_path.append(self.path)
            original(self)
        server.httpd.RequestHandlerClass.answer = answer
        result, doc = llm_json(server.url + "?api-version=2024-06-01")
        check(result.returncode == 0 and doc["verdict"] == "correct", "exit status", result)
        check(handler_path == ["/v1/chat/completions?api-version=2024-06-01"], f"the path: {handler_path}", result)


def case_key_never_written():
    with tempfile.TemporaryDirectory() as tmp:
        transcript = pathlib.Path(tmp) / "t.jsonl"
        echo = json.dumps({"error": {"message": "Incorrect API key provided: " + KEY}}).encode()
        with Server([("status", 401, echo)]) as server:
            result, _ = llm_json(server.url, "--transcript", str(transcript))
            check(result.returncode == 1 and "llm-auth-failed" in ids_in(result), "[llm-auth-failed]", result)
            check("[redacted]" in result.err, "the echoed key is redacted", result)
        text = transcript.read_text()
        check(KEY not in text, "the key is in the transcript")
        check("[redacted]" in text, "the echoed key is redacted in the transcript")
        # A replay sends no key, but the key of the environment is redacted all the same from what a
        # recorded body echoes (a transcript recorded without redaction, or by hand).
        raw = text.replace("[redacted]", KEY)
        unredacted = pathlib.Path(tmp) / "raw.jsonl"
        unredacted.write_text(raw)
        again = pathlib.Path(tmp) / "again.jsonl"
        replayed = run([ID1, "--replay", str(unredacted), "--model", "test-model", "--format", "json",
                        "--transcript", str(again)])
        common(replayed)
        check(replayed.returncode == 1 and "llm-auth-failed" in ids_in(replayed), "[llm-auth-failed]", replayed)
        check("[redacted]" in replayed.err, "the echoed key is redacted in a replay", replayed)
        check(KEY not in again.read_text(), "the key is in the transcript of a replay")


# ---------------------------------------------------------------- transcripts and replay


def case_transcript_and_replay():
    with tempfile.TemporaryDirectory() as tmp:
        transcript = pathlib.Path(tmp) / "t.jsonl"
        with Server([("status", 429, b"{}", {"Retry-After": "1"}), ("reply", "ordering-reversed.md"),
                     ("reply", "names-turn-left.md")]) as server:
            live, live_doc = llm_json(server.url, "--transcript", str(transcript))
            check(live.returncode == 0 and live_doc["succeeded_round"] == 2, "the live run", live)
        # The server is gone: the replay uses no network.
        records = [json.loads(line) for line in transcript.read_text().splitlines()]
        check([r["type"] for r in records] == ["session", "exchange", "exchange", "exchange", "result"],
              f"records {[r['type'] for r in records]}")
        check(records[0]["prompt"] == "v1" and records[0]["model"] == "test-model", "the session record")
        check(KEY not in transcript.read_text(), "the key is in the transcript")
        replayed, doc = llm_json("http://127.0.0.1:9/v1", "--replay", str(transcript))
        check(replayed.returncode == 0, "the replay", replayed)
        for key in ("verdict", "constraints", "succeeded_round", "maneuvers"):
            check(doc[key] == live_doc[key], f"the replay's {key}", replayed)
        check(doc["replayed"] is True, "replayed: true", replayed)
        without_url = run([ID1, "--replay", str(transcript), "--model", "test-model"])
        common(without_url)
        check(without_url.returncode == 0 and "replayed" in without_url.out, "--replay without --llm", without_url)
        # Another instruction asks other questions.
        other, _ = llm_json("http://127.0.0.1:9/v1", "--replay", str(transcript),
                            instruction="Turn right at the next junction.")
        check(other.returncode == 1 and "llm-replay-mismatch" in ids_in(other), "[llm-replay-mismatch]", other)
        check(f"{transcript}:2:" in other.err, "the mismatch names the transcript line", other)
        # A transcript that ends too early.
        short = pathlib.Path(tmp) / "short.jsonl"
        short.write_text("\n".join(transcript.read_text().splitlines()[:3]) + "\n")
        ran_out, _ = llm_json("http://127.0.0.1:9/v1", "--replay", str(short))
        check(ran_out.returncode == 1 and "llm-replay-exhausted" in ids_in(ran_out), "[llm-replay-exhausted]",
              ran_out)
        same = run([ID1, "--replay", str(transcript), "--model", "test-model", "--transcript", str(transcript)])
        check(same.returncode == 2 and "same file" in same.err, "--transcript equal to --replay", same)


def case_hostile_transcripts():
    with tempfile.TemporaryDirectory() as tmp:
        cases = {
            "deep.jsonl": "[" * 100000 + "]" * 100000 + "\n",
            "binary.jsonl": "\x00\x01\x02 not json\n",
            "wrong-type.jsonl": '{"type": "exchange", "request": {"body": {}}, "response": {"status": "200"}}\n',
        }
        for name, text in cases.items():
            path = pathlib.Path(tmp) / name
            path.write_text(text)
            result, _ = llm_json("http://127.0.0.1:9/v1", "--replay", str(path))
            check(result.returncode in (1, 2), f"{name}: refused", result)
            check(ids_in(result) & {"llm-transcript-invalid", "binary-input", "invalid-utf8"}, f"{name}: id", result)
        directory = run([ID1, "--replay", tmp, "--model", "m"])
        check(directory.returncode == 2 and "io-error" in ids_in(directory), "a directory as --replay", directory)
        # Fields that are there but not what a transcript holds: refused at their line, never read
        # as something else ("HTTP -9223372036854775808", "the body is empty", round 0).
        exchange = {"type": "exchange", "round": 1, "attempt": 1, "request": {"body": {}},
                    "response": {"status": 200, "body": "{}"}}
        fields = {
            "round-string": ({"round": "1"}, None, '"round" must be a whole number from 1 to 1000000'),
            "round-huge": ({"round": 10 ** 100}, None, '"round" must be a whole number'),
            "attempt-zero": ({"attempt": 0}, None, '"attempt" must be a whole number'),
            "status-2^63": (None, {"status": 2 ** 63}, '"status" must be an HTTP status from 100 to 599'),
            "status-negative": (None, {"status": -1}, '"status" must be an HTTP status'),
            "status-42": (None, {"status": 42}, '"status" must be an HTTP status'),
            "body-object": (None, {"body": {"choices": []}}, '"body" must be a string (the body as received), not object'),
        }
        for name, (outer, inner, text) in fields.items():
            record = json.loads(json.dumps(exchange))
            record.update(outer or {})
            record["response"].update(inner or {})
            path = pathlib.Path(tmp) / (name + ".jsonl")
            path.write_text('{"type": "session", "format": 1}\n' + json.dumps(record) + "\n")
            result, _ = llm_json("http://127.0.0.1:9/v1", "--replay", str(path))
            check(result.returncode == 1 and "llm-transcript-invalid" in ids_in(result), f"{name}: refused", result)
            check(f"{path.name}:2:" in result.err and text in result.err, f"{name}: at its line, saying {text!r}", result)


def case_key_with_line_break():
    """A key that would end its header line and add one of its own is refused, not sent, not shown."""
    with Server([("reply", "good-positional.md")]) as server:
        result = run([ID1, "--llm", server.url, "--model", "m"], env={"HUMANAV_LLM_API_KEY": "sk-a\r\nX-Injected: 1"})
        common(result)
        check(result.returncode == 2 and "holds a space or a control character" in result.err, "refused", result)
        check("sk-a" not in result.err and "X-Injected" not in result.err, "the key is not shown", result)
        check(not server.requests, "nothing was sent")


def case_redirect_not_followed():
    with Server([("status", 302, b"", {"Location": "http://127.0.0.1:9/elsewhere"})]) as server:
        result, _ = llm_json(server.url)
        check(result.returncode == 1 and "llm-server-error" in ids_in(result), "[llm-server-error]", result)
        check("HTTP 302" in result.err and len(server.requests) == 1, "not followed", result)


def case_usage():
    for args, text in ((["--model", "m"], "--model needs --llm URL"),
                       (["--llm", "http://127.0.0.1:9/v1"], "--llm needs --model NAME"),
                       (["--llm", "http://127.0.0.1:9/v1", "--model", "m", "--rounds", "0"], "--rounds needs"),
                       (["--llm", "http://127.0.0.1:9/v1", "--model", "m", "--rounds", "21"], "--rounds needs"),
                       (["--llm", "http://127.0.0.1:9/v1", "--model", "m", "--request-timeout", "-1"], "seconds"),
                       (["--llm", "http://127.0.0.1:9/v1", "--model", "m", "--traffic", "left"], "--traffic left"),
                       (["--llm", "http://127.0.0.1:9/v1", "--model", "m", "--allow-scripts"], "untrusted"),
                       (["--llm", "http://127.0.0.1:9/v1", "--model", "m", "--from", "clingo"], "--from"),
                       (["--expect", "left"], "--expect needs --llm URL")):
        result = run([ID1, *args])
        common(result)
        check(result.returncode == 2 and text in result.err, f"usage error for {args}", result)


# ---------------------------------------------------------------- eval --llm

DATA = HERE.parent / "data"
EVAL_SUITE = ("# two of the paper's instructions (tests/data/paper-suite.tsv)\n"
              "ID0\tGo straight at the first junction, then turn right.\tstraight,right\n"
              f"ID1\t{ID1}\tleft,straight,right\n")
EVAL_IDS = {"ID0": "Go straight at the first junction, then turn right.", "ID1": ID1}


class RoutedScript(Script):
    """Answers by (model, instruction id): eval's rows run in parallel, in no fixed order. `routes`
    maps (model, id) to a list of steps (one per request of that row; the last repeats)."""

    def __init__(self, routes):
        super().__init__([])
        self.routes = routes
        self.seen = {}

    def next(self, headers, body):
        with self.lock:
            self.requests.append((headers, body))
            doc = json.loads(body)
            prompt = doc["messages"][1]["content"]
            ids = [i for i, text in EVAL_IDS.items() if text in prompt]
            key = (doc["model"], ids[0] if len(ids) == 1 else "?")
            n = self.seen.get(key, 0)
            self.seen[key] = n + 1
            steps = self.routes.get(key, [("status", 404, b'{"error":{"message":"no route in the test"}}')])
            return steps[min(n, len(steps) - 1)]


def eval_run(args, env=None, timeout=120):
    result = subprocess.run([HUMANAV, "eval", *args], capture_output=True, env=environment(env), timeout=timeout)
    result.out = result.stdout.decode("utf-8", "replace")
    result.err = result.stderr.decode("utf-8", "replace")
    common(result)
    return result


def eval_json(args, env=None):
    result = eval_run([*args, "--format", "json"], env=env)
    doc = None
    if result.returncode == 0:
        try:
            doc = json.loads(result.out)
        except json.JSONDecodeError:
            check(False, "standard output is not JSON", result)
    return result, doc


def fixture(model, name):
    """A reply of tests/data/replies (written for tests) as a step."""
    return ("content", (DATA / "replies" / model / name).read_text())


def rows_of(doc):
    return {(r["model"], r["id"]): r for r in doc["rows"]}


TABLE_COLUMNS = ("id", "model", "status", "syntax", "semantic", "verdict", "lines", "syntax_repaired",
                 "semantic_repaired", "verdict_repaired", "lines_repaired", "changes", "diagnostics",
                 "diagnostics_repaired")


def table_of(csv_text):
    import csv
    import io
    return [tuple(row[c] for c in TABLE_COLUMNS) for row in csv.DictReader(io.StringIO(csv_text))]


TWO_MODELS = {
    ("model-a", "ID0"): [fixture("fixture-good", "ID0.md")],
    ("model-a", "ID1"): [("reply", "good-positional.md")],
    ("model-b", "ID0"): [fixture("fixture-fixable", "ID0.md")],  # a missing period: humanav repairs it
    ("model-b", "ID1"): [("reply", "ordering-reversed.md"), ("reply", "good-positional.md")],  # round 2
}


def case_eval_two_models():
    """Two models, every row verified; the conversation is translate --llm's; --save-responses then
    --responses gives the same table; --transcript then --replay gives it with no server."""
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        suite = tmp / "suite.tsv"
        suite.write_text(EVAL_SUITE)
        saved, transcript = tmp / "saved", tmp / "eval.jsonl"
        with Server(RoutedScript(TWO_MODELS)) as server:
            result, doc = eval_json([str(suite), "--llm", server.url, "--model", "model-b", "--model", "model-a",
                                     "--save-responses", str(saved), "--transcript", str(transcript), "--jobs", "2"])
            check(result.returncode == 0, "exit status", result)
            check(result.err == "", "standard error is empty (piped, no failed row)", result)
            check(doc["source"] == "llm" and doc["models"] == ["model-a", "model-b"], "source and models", result)
            check(doc["llm"]["url"] == server.url and doc["llm"]["rounds"] == 3, "the llm block", result)
            rows = rows_of(doc)
            check([(r["model"], r["id"]) for r in doc["rows"]] ==
                  [("model-a", "ID0"), ("model-b", "ID0"), ("model-a", "ID1"), ("model-b", "ID1")], "row order")
            for key, row in rows.items():
                check(row["status"] == "assessed" and row["after"]["semantic_correct"], f"{key} verified", result)
            check(rows[("model-a", "ID0")]["before"]["semantic_correct"] and rows[("model-a", "ID0")]["rounds"] == 1,
                  "model-a ID0: correct as written, 1 round", result)
            fixed = rows[("model-b", "ID0")]
            check(not fixed["before"]["syntax_valid"] and fixed["after"]["syntax_valid"] and fixed["rounds"] == 1,
                  "model-b ID0: repaired by humanav in round 1", result)
            check("missing-period" in fixed["before"]["diagnostics"], "the diagnostic of the repaired row", result)
            check(rows[("model-b", "ID1")]["rounds"] == 2, "model-b ID1: correct in round 2", result)
            check(len(server.requests) == 5, f"5 requests, not {len(server.requests)}")
            for headers, _ in server.requests:
                auth = {k.lower(): v for k, v in headers.items()}.get("authorization")
                check(auth == "Bearer " + KEY, "every request carries the key")
            eval_bodies = [json.loads(b) for _, b in server.requests]
        # The same question as translate --llm asks it (same prompt, model, temperature).
        with Server([("reply", "good-positional.md")]) as server:
            run([ID1, "--llm", server.url, "--model", "model-a"])
            translate_body = server.body(0)
        check(translate_body in eval_bodies, "eval's request for ID1 is translate --llm's")
        # The md table: where the replies came from, and the rounds (model-b's ID1: round 2).
        md = eval_run([str(suite), "--replay", str(transcript)])
        check(md.returncode == 0 and f"replies replayed from {transcript} (prompt v1, dlv, up to 3 rounds)" in md.out,
              "the md header", md)
        check(re.search(r"\| model-b \| ✓ \| ✓ \| \d+ \| ✓ \| ✓ \| \d+ \| 2 \| — \|", md.out), "the md row", md)
        # Saved replies, one file per row, re-assessed offline: the same table.
        check(sorted(str(p.relative_to(saved)) for p in saved.rglob("*.md")) ==
              ["model-a/ID0.md", "model-a/ID1.md", "model-b/ID0.md", "model-b/ID1.md"], "the saved files")
        check((saved / "model-b" / "ID1.md").read_text() == reply_text("good-positional.md"), "the last reply saved")
        live = eval_run([str(suite), "--replay", str(transcript), "--format", "csv"])
        check(live.returncode == 0, "--replay with no server", live)
        in_process = eval_run([str(suite), "--replay", str(transcript), "--format", "csv", "--no-isolation"])
        check(in_process.out == live.out, "--no-isolation gives the same rows", in_process)
        offline = eval_run([str(suite), "--responses", str(saved), "--to", "dlv", "--format", "csv"])
        check(offline.returncode == 0, "--responses of the saved replies", offline)
        check(table_of(live.out) == table_of(offline.out), "--responses gives the table of the live run:\n"
              + live.out + "\n" + offline.out)
        text = transcript.read_text()
        check(KEY not in text, "the key is in the transcript")
        sessions = [json.loads(l) for l in text.splitlines() if json.loads(l)["type"] == "session"]
        check(sorted((r["model"], r["id"]) for r in sessions) == sorted(TWO_MODELS), "one session per row")
        # The replay gives the JSON rows of the live run (with its rounds).
        replayed, again = eval_json([str(suite), "--replay", str(transcript)])
        check(replayed.returncode == 0 and again["source"] == "replay", "replay", replayed)
        for key, row in rows_of(again).items():
            for field in ("status", "rounds", "before", "after"):
                check(row[field] == rows[key][field], f"the replay's {key} {field}", replayed)
        # One model of the transcript; and a model it does not hold is a row that says so.
        one = eval_run([str(suite), "--replay", str(transcript), "--model", "model-a", "--model", "model-c",
                        "--format", "csv"])
        check(one.returncode == 0 and "ID0,model-c,llm-error," in one.out, "an unrecorded model", one)
        check("records no exchange for model 'model-c'" in one.out and "llm-replay-exhausted" in one.out,
              "the message", one)
        check("1 of" not in one.err and "2 of 4 rows got no reply" in one.err, "the note on stderr", one)
        # A transcript of translate is not one of eval.
        single = tmp / "translate.jsonl"
        with Server([("reply", "good-positional.md")]) as server:
            run([ID1, "--llm", server.url, "--model", "model-a", "--transcript", str(single)])
        wrong = eval_run([str(suite), "--replay", str(single)])
        check(wrong.returncode == 2 and "not a transcript of eval" in wrong.err, "translate's transcript", wrong)


def case_eval_retry_429():
    with tempfile.TemporaryDirectory() as tmp:
        suite = pathlib.Path(tmp) / "suite.tsv"
        suite.write_text(EVAL_SUITE)
        transcript = pathlib.Path(tmp) / "t.jsonl"
        routes = {("m", "ID1"): [("status", 429, b'{"error":{"message":"rate limited"}}', {"Retry-After": "1"}),
                                 ("reply", "good-positional.md")],
                  ("m", "ID0"): [fixture("fixture-good", "ID0.md")]}
        with Server(RoutedScript(routes)) as server:
            result, doc = eval_json([str(suite), "--llm", server.url, "--model", "m", "--transcript", str(transcript)])
            check(result.returncode == 0, "exit status", result)
            check(all(r["status"] == "assessed" and r["after"]["semantic_correct"] for r in doc["rows"]), "rows", result)
            check(len(server.requests) == 3, "the 429 was retried once")
        exchanges = [json.loads(l) for l in transcript.read_text().splitlines() if '"exchange"' in l]
        id1 = [e["response"]["status"] for e in exchanges if ID1 in e["request"]["body"]["messages"][1]["content"]]
        check(id1 == [429, 200], f"the transcript records the 429 and its retry: {id1}")
        check(all(e["response"]["retry_after"] == 1 for e in exchanges if e["response"]["status"] == 429),
              "Retry-After recorded")


def case_eval_failures():
    """Each failure is its row, with the reason; the other rows go on; exit 0 with a note."""
    with tempfile.TemporaryDirectory() as tmp:
        suite = pathlib.Path(tmp) / "suite.tsv"
        suite.write_text(EVAL_SUITE)
        routes = {
            ("good", "ID1"): [("reply", "good-positional.md")],
            ("good", "ID0"): [fixture("fixture-good", "ID0.md")],
            ("auth", "ID1"): [("status", 401, b'{"error":{"message":"invalid api key"}}')],
            ("e500", "ID1"): [("status", 500, b"boom")],
            ("drop", "ID1"): [("drop",)],
            ("cut", "ID1"): [("raw", TRUNCATED)],
            ("empty", "ID1"): [("content", "", "length")],
        }
        for model in ("auth", "e500", "drop", "cut", "empty"):
            routes[(model, "ID0")] = [fixture("fixture-good", "ID0.md")]
        models = [a for m in ("good", "auth", "e500", "drop", "cut", "empty") for a in ("--model", m)]
        with Server(RoutedScript(routes)) as server:
            result, doc = eval_json([str(suite), "--llm", server.url, *models, "--jobs", "6"])
        check(result.returncode == 0, "exit 0: the table was written", result)
        check("5 of 12 rows got no reply from the model" in result.err, "the note on stderr", result)
        rows = rows_of(doc)
        for model in ("good", "auth", "e500", "drop", "cut", "empty"):
            check(rows[(model, "ID0")]["status"] == "assessed", f"{model} ID0 goes on", result)
        check(rows[("good", "ID1")]["status"] == "assessed", "good ID1", result)
        for model, text in (("auth", "[llm-auth-failed]"), ("e500", "HTTP 500 Internal Server Error (after 4 attempts)"),
                            ("drop", "[llm-connection-failed]"), ("cut", "[llm-bad-response]"),
                            ("empty", "[llm-empty-reply]")):
            row = rows[(model, "ID1")]
            check(row["status"] == "llm-error" and row["before"] is None, f"{model}: llm-error", result)
            check(text in row["message"] and row["message"].startswith("round 1: "), f"{model}: {row['message']}",
                  result)
        summary = {s["model"]: s for s in doc["summary"]}
        check(summary["auth"]["unavailable"] == 1 and summary["good"]["unavailable"] == 0, "the summary", result)
        # Nothing listens: every row says so.
        refused = eval_run([str(suite), "--llm", f"http://127.0.0.1:{closed_port()}/v1", "--model", "m",
                            "--format", "csv"])
        check(refused.returncode == 0 and refused.out.count(",llm-error,") == 2, "refused rows", refused)
        check("refused the connection" in refused.out and "[llm-connection-failed]" in refused.out, "why", refused)


def case_eval_parallel_and_time_limit():
    """--jobs rows ask at once, never more; --time-limit covers the checking, not the wait for the model."""
    with tempfile.TemporaryDirectory() as tmp:
        suite = pathlib.Path(tmp) / "suite.tsv"
        suite.write_text(EVAL_SUITE)
        good_id0 = "../../data/replies/fixture-good/ID0.md"  # relative to tests/llm/replies
        # Each reply takes longer than --time-limit; the checking takes about 50 ms here, and the margin
        # is wide because CI ran a row's checking past 1 s under load (ctest -j beside the corpora).
        routes = {(model, "ID0"): [("slow", 5, good_id0)] for model in ("m", "n")}
        routes.update({(model, "ID1"): [("slow", 5, "good-positional.md")] for model in ("m", "n")})
        with Server(RoutedScript(routes)) as server:
            result = eval_run([str(suite), "--llm", server.url, "--model", "m", "--model", "n", "--jobs", "2",
                               "--time-limit", "4", "--format", "csv"])
            check(result.returncode == 0 and result.out.count(",assessed,1,1,correct,") == 4, "not timed out",
                  result)
            check(server.script.max_active == 2, f"{server.script.max_active} requests at once, not --jobs 2")


def case_eval_hostile_model_names():
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        suite = tmp / "suite.tsv"
        suite.write_text(f"ID1\t{ID1}\tleft,straight,right\n")
        saved = tmp / "deep" / "saved"
        names = ["../../etc", "a/b", ".hidden", "..", "/abs", "ok"]
        with Server([("reply", "good-positional.md")]) as server:
            result = eval_run([str(suite), "--llm", server.url, *[a for n in names for a in ("--model", n)],
                               "--save-responses", str(saved), "--format", "csv"])
            check(result.returncode == 0, "exit status", result)
            check({json.loads(b)["model"] for _, b in server.requests} == set(names), "the names are sent as given")
        check(result.out.count(",assessed,") == len(names), "every row assessed", result)
        found = sorted(str(p.relative_to(tmp)) for p in tmp.rglob("*") if p.is_file() and p != suite)
        check(found == sorted(f"deep/saved/{d}/ID1.md" for d in ("_.._.._etc", "a_b", "_.hidden", "_..", "_abs",
                                                                  "ok")), f"files only inside DIR: {found}")
        offline = eval_run([str(suite), "--responses", str(saved), "--format", "csv"])
        check(offline.returncode == 0 and offline.out.count(",assessed,") == len(names), "re-assessed", offline)
        # A symlink already in DIR is replaced, never written through; a symlinked model directory is refused.
        victim = tmp / "victim.txt"
        victim.write_text("keep\n")
        link = saved / "ok" / "ID1.md"
        link.unlink()
        link.symlink_to(victim)
        with Server([("reply", "good-positional.md")]) as server:
            again = eval_run([str(suite), "--llm", server.url, "--model", "ok", "--save-responses", str(saved),
                              "--format", "csv"])
        check(again.returncode == 0 and victim.read_text() == "keep\n" and not link.is_symlink() and link.is_file(),
              "a symlink in DIR is replaced, not written through", again)
        (tmp / "elsewhere").mkdir()
        (saved / "lnk").symlink_to(tmp / "elsewhere")
        refused = eval_run([str(suite), "--llm", "http://127.0.0.1:9/v1", "--model", "lnk", "--save-responses",
                            str(saved)])
        check(refused.returncode == 2 and "symbolic link" in refused.err, "a symlinked model directory is refused",
              refused)
        for bad, text in ((["--model", "a/b", "--model", "a_b"], "would share the directory"),
                          (["--model", "x\ny"], "control character"),
                          (["--model", ""], "--model needs a name"),
                          (["--model", "x" * 201], "at most 200 bytes"),
                          (["--model", "m", "--model", "m"], "given twice")):
            refused = eval_run([str(suite), "--llm", "http://127.0.0.1:9/v1", *bad, "--save-responses",
                                str(tmp / "other")])
            check(refused.returncode == 2 and text in refused.err, f"{bad!r} refused", refused)
        check(not (tmp / "other").exists() or not any((tmp / "other").iterdir()), "nothing saved for a refused run")


def case_eval_usage():
    with tempfile.TemporaryDirectory() as tmp:
        suite = pathlib.Path(tmp) / "suite.tsv"
        suite.write_text(EVAL_SUITE)
        deep, binary = pathlib.Path(tmp) / "deep.jsonl", pathlib.Path(tmp) / "binary.jsonl"
        deep.write_text("[" * 100000 + "]" * 100000 + "\n")
        binary.write_bytes(b"\x00\x01\x02 not json\n")
        url = "http://127.0.0.1:9/v1"
        for args, text in (
                (["--llm", url, "--model", "m", "--responses", str(DATA / "replies")], "two sources of replies"),
                (["--replay", str(suite), "--responses", str(DATA / "replies")], "two sources of replies"),
                (["--llm", url], "--llm needs --model NAME"),
                (["--responses", str(DATA / "replies"), "--model", "m"], "--model needs --llm URL"),
                (["--responses", str(DATA / "replies"), "--save-responses", tmp], "--save-responses needs --llm"),
                (["--responses", str(DATA / "replies"), "--rounds", "2"], "--rounds needs --llm"),
                (["--llm", url, "--model", "m", "--rounds", "0"], "--rounds needs a number from 1 to 20"),
                (["--llm", url, "--model", "m", "--to", "dlv2"], "dlv or clingo"),
                (["--llm", url, "--model", "m", "--from", "dlv"], "--from does not apply"),
                (["--llm", "ftp://127.0.0.1/v1", "--model", "m"], "[llm-bad-url]"),
                (["--llm", url, "--model", "m", "--transcript", tmp], "is a directory"),
                (["--replay", str(suite)], "not a transcript record"),
                (["--replay", tmp], "is a directory"),
                (["--replay", str(deep)], "nested deeper than"),
                (["--replay", str(binary)], "binary"),
                (["--llm", url, "--model", "m", "--transcript", str(suite)], "is the input"),
                (["--llm", url, "--model", "m", "--transcript", f"{tmp}/t", "-o", f"{tmp}/./t"], "the same file")):
            result = eval_run([str(suite), *args])
            check(result.returncode == 2 and text in result.err, f"usage error for {args}", result)
        key = eval_run([str(suite), "--llm", url, "--model", "m"], env={"HUMANAV_LLM_API_KEY": "sk-a\nX: 1"})
        check(key.returncode == 2 and "holds a space or a control character" in key.err and "sk-a" not in key.err,
              "a key with a line break", key)


# A body that is exactly its Content-Length long, but whose JSON stops in the middle.
CUT = b'{"choices":[{"message":{"content":"tur'
TRUNCATED = b"HTTP/1.1 200 OK\r\nContent-Type: application/json\r\nContent-Length: %d\r\n\r\n%s" % (len(CUT), CUT)

CASES = {
    "request_and_prompt": case_request_and_prompt,
    "good_positional": expect_round1("good-positional.md", True),
    "listing1_correct_on_three_junctions_only": case_listing1_correct_on_three_junctions_only,
    "listing1_fixed_in_round2": case_listing1_fixed_in_round2,
    "good_markdown_prose": expect_round1("good-prose-two-blocks.md", True),
    "fixable_syntax_missing_period": expect_round1("syntax-missing-period.md", False),
    "fixable_syntax_prolog": expect_round1("syntax-prolog.md", False),
    "fixable_names": expect_round1("names-turn-left.md", False),
    # Correct in clingo as the model wrote it, but DLV was asked for: the constraints are DLV.
    "fixable_dialect": expect_round1("dialect-clingo-set-aggregate.md", True, other_dialect=True),
    "text_output": case_text_output,
    "ordering_fixed_in_round2": case_ordering_fixed_in_round2,
    "contradiction_feedback": case_contradiction_feedback,
    "never_correct": case_never_correct,
    "never_correct_text": case_never_correct_text,
    "solver_crash_costs_one_round": case_solver_crash_costs_one_round,
    "grounding_blowup_costs_one_round": case_grounding_blowup_costs_one_round,
    "hostile_script": case_hostile_script,
    "hostile_include": case_hostile_include,
    "huge_content": case_huge_content,
    "no_code": case_no_code,
    "scenario_landmark": case_scenario_landmark,
    "expect_flag": case_expect_flag,
    "clingo_target": case_clingo_target,
    "retry_429": case_retry_429,
    "retry_500": case_retry_500,
    "dropped_then_good": case_dropped_then_good,
    "dropped_always": expect_error([("drop",)], "llm-connection-failed",
                                   "closed the connection before its reply was complete (after 4 attempts)"),
    "slow_timeout": expect_error([("slow", 5, "good-positional.md")], "llm-timeout",
                                 "did not finish its reply within 1 s", "--request-timeout", "1"),
    "http_404": expect_error([("status", 404, b'{"error":{"message":"model not found"}}')], "llm-server-error",
                             "HTTP 404 Not Found; the server says: 'model not found'"),
    "http_500_always": expect_error([("status", 500, b"boom")], "llm-server-error",
                                    "HTTP 500 Internal Server Error (after 4 attempts)"),
    "bad_key": expect_error([("status", 401, b'{"error":{"message":"invalid api key"}}')], "llm-auth-failed",
                            "refused the request with HTTP 401 Unauthorized: the API key is not accepted"),
    "truncated_json": expect_error([("raw", TRUNCATED)], "llm-bad-response", "(a truncated body)"),
    "cut_short_of_content_length": expect_error([("raw", b"HTTP/1.1 200 OK\r\nContent-Length: 400\r\n\r\n" + CUT)],
                                                "llm-connection-failed", "closed the connection before its reply was"),
    "not_json": expect_error([("status", 200, b"<html>hello</html>")], "llm-bad-response", "not JSON at byte"),
    "empty_reply": expect_error([("content", "", "length")], "llm-empty-reply", "finish_reason: 'length'"),
    "huge_50mb": expect_error([("huge", 50 << 20)], "llm-reply-too-large", "sent more than 4 MiB"),
    "endless_chunked": expect_error([("endless",)], "llm-reply-too-large", "sent more than 4 MiB"),
    "deep_json": expect_error([("status", 200, b"[" * 100000 + b"]" * 100000)], "llm-bad-response",
                              "nested deeper than 64 levels"),
    "invalid_utf8": expect_error([("status", 200, b'{"choices":[{"message":{"content":"\xff\xfe"}}]}')],
                                 "llm-bad-response", "not valid UTF-8"),
    "refused": case_refused,
    "bad_url": case_bad_url,
    "key_in_clear": case_key_in_clear,
    "query_after_the_path": case_query_after_the_path,
    "not_http": expect_error([("raw", b"SSH-2.0-OpenSSH_9.6\r\n")], "llm-bad-response", "did not answer in HTTP"),
    "key_never_written": case_key_never_written,
    "transcript_and_replay": case_transcript_and_replay,
    "hostile_transcripts": case_hostile_transcripts,
    "key_with_line_break": case_key_with_line_break,
    "redirect_not_followed": case_redirect_not_followed,
    "usage": case_usage,
    "eval_two_models": case_eval_two_models,
    "eval_retry_429": case_eval_retry_429,
    "eval_failures": case_eval_failures,
    "eval_parallel_and_time_limit": case_eval_parallel_and_time_limit,
    "eval_hostile_model_names": case_eval_hostile_model_names,
    "eval_usage": case_eval_usage,
}


# ---------------------------------------------------------------- the golden transcripts

# tests/golden/llm/NAME.jsonl: recorded here against the test server, replayed by the golden case
# NAME.lp with --replay (so the golden cases need no network and no server). The instruction and
# the flags must be those of the case file.
GOLDEN_RECORDINGS = {
    "auth-failed": ([("status", 401, b'{"error":{"message":"invalid api key"}}')], []),
    "server-error": ([("status", 404, b'{"error":{"message":"model not found"}}')], []),
    "bad-response": ([("raw", TRUNCATED)], []),
    "empty-reply": ([("content", "", "length")], []),
    "reply-too-large": ([("huge", 50 << 20)], []),
    "timeout": ([("slow", 3, "good-positional.md")], ["--request-timeout", "1"]),
    "not-correct": ([("reply", "ordering-reversed.md")], ["--rounds", "2"]),
}

# examples/llm/NAME.jsonl: the transcripts the README tour replays (replies written for tests).
EXAMPLE_RECORDINGS = {
    "ID1-two-rounds": ([("reply", "ordering-reversed.md"), ("reply", "syntax-missing-period.md")], []),
}


def record_golden():
    recordings = [(GOLDEN / f"{name}.jsonl", steps, extra) for name, (steps, extra) in GOLDEN_RECORDINGS.items()]
    recordings += [(HERE.parent.parent / "examples" / "llm" / f"{name}.jsonl", steps, extra)
                   for name, (steps, extra) in EXAMPLE_RECORDINGS.items()]
    for path, steps, extra in recordings:
        with Server(steps) as server:
            run([ID1, "--llm", server.url, "--model", "test-model", "--transcript", str(path), *extra])
        # The URL of a server that is gone says nothing; keep the files stable.
        lines = [json.loads(line) for line in path.read_text().splitlines()]
        for record in lines:
            if record.get("type") == "session":
                record["url"] = "http://127.0.0.1:8080/v1"
                record["recorded_by"] = "tests/llm/run_llm_tests.py --record-golden (replies written for tests)"
            if record.get("type") == "exchange":
                record["request"]["url"] = "http://127.0.0.1:8080/v1/chat/completions"
        path.write_text("".join(json.dumps(r, ensure_ascii=False) + "\n" for r in lines))
        print(f"recorded {path.relative_to(HERE.parent.parent)}")
    refused = GOLDEN / "connection-failed.jsonl"
    run([ID1, "--llm", f"http://127.0.0.1:{closed_port()}/v1", "--model", "test-model", "--transcript", str(refused)])
    lines = [json.loads(line) for line in refused.read_text().splitlines()]
    for record in lines:
        if record.get("type") == "session":
            record["url"] = "http://127.0.0.1:9/v1"
            record["recorded_by"] = "tests/llm/run_llm_tests.py --record-golden"
        if record.get("type") == "exchange":
            record["request"]["url"] = "http://127.0.0.1:9/v1/chat/completions"
            record["response"]["detail"] = "Failed to connect to 127.0.0.1 port 9: Couldn't connect to server"
    refused.write_text("".join(json.dumps(r, ensure_ascii=False) + "\n" for r in lines))
    print(f"recorded {refused.relative_to(HERE.parent.parent)}")


def main():
    global HUMANAV
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    HUMANAV = str(pathlib.Path(sys.argv[1]).resolve())
    names = sys.argv[2:]
    if names == ["--list"]:
        print("\n".join(CASES))
        return 0
    if names == ["--record-golden"]:
        record_golden()
        return 0
    for name in names or list(CASES):
        if name not in CASES:
            print(f"unknown case {name}")
            return 2
        try:
            CASES[name]()
            print(f"ok {name}")
        except Failure as failure:
            failures.append(name)
            print(f"FAIL {name}: {failure}")
        except subprocess.TimeoutExpired as timeout:
            failures.append(name)
            print(f"FAIL {name}: humanav did not finish within {timeout.timeout} s (a hang)")
    print(f"{len(failures)} of {len(names or CASES)} failed" if failures else "all passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
