#!/usr/bin/env python3
"""`humanav lsp` driven over pipes: the protocol (initialize, didOpen, didChange, publishDiagnostics,
codeAction, hover, definition, documentSymbol, shutdown, exit) and hostile sessions (truncated
headers, a Content-Length larger than the body, invalid JSON, deep nesting, requests before
initialize, unknown methods, bad params, a 50 MB document, a binary document, a client that stops
reading). Every read has a timeout: a server that hangs fails the test.

usage: lsp_test.py HUMANAV ROOT"""
import json
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lsp_client import Server  # noqa: E402

HUMANAV, ROOT = sys.argv[1], sys.argv[2]
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what)


def case(function):
    try:
        function()
        print("ok:", function.__name__)
    except Exception as error:  # a timeout, a closed pipe, an assertion
        failures.append("%s: %r" % (function.__name__, error))
        print("FAIL: %s: %r" % (function.__name__, error))
    return function


def doc(uri):
    return {"textDocument": {"uri": uri}}


def at(uri, line, character):
    return {"textDocument": {"uri": uri}, "position": {"line": line, "character": character}}


REPLY = open(os.path.join(ROOT, "tests/golden/reply/missing-period.md")).read()
PROLOG = open(os.path.join(ROOT, "tests/golden/syntax/prolog-is.lp")).read()


@case
def protocol():
    s = Server(HUMANAV)
    reply = s.initialize({"dialect": "auto", "kb": "auto"})
    caps = reply["result"]["capabilities"]
    check(caps["textDocumentSync"]["change"] == 1 and caps["hoverProvider"] and caps["definitionProvider"], caps)
    uri = "file:///work/reply%20one.md"
    s.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "languageId": "markdown", "version": 1, "text": REPLY}})
    diags = s.diagnostics(uri, 1)
    period = [d for d in diags if d["code"] == "missing-period"]
    check(len(period) == 1, diags)
    d = period[0]
    # The reply's own line 5, column 17 (0-based 4:16), as `check` says 5:17.
    check(d["range"]["start"] == {"line": 4, "character": 16}, d["range"])
    check(d["severity"] == 1 and d["source"] == "humanav", d)
    check(d["codeDescription"]["href"].endswith("/docs/diagnostics/missing-period.md"), d)
    check(os.path.exists(d["codeDescription"]["href"][len("file://"):]), "the doc page exists")
    check(d["relatedInformation"][0]["message"] == "every fact, rule and directive ends with '.'", d)
    actions = s.request("textDocument/codeAction", {**doc(uri), "range": d["range"], "context": {"diagnostics": [d]}})["result"]
    check([a["kind"] for a in actions] == ["quickfix", "source.fixAll"], actions)
    edit = actions[0]["edit"]["changes"][uri][0]
    check(edit == {"range": {"start": {"line": 4, "character": 17}, "end": {"line": 4, "character": 17}}, "newText": "."}, edit)
    hover = s.request("textDocument/hover", at(uri, 4, 3))["result"]["contents"]["value"]
    check("cross_straight(step)" in hover and "output predicate" in hover and "goes straight" in hover, hover)
    # Hover on the diagnostic links its page.
    hover = s.request("textDocument/hover", at(uri, 4, 16))["result"]["contents"]["value"]
    check("[missing-period]" in hover and "missing-period.md" in hover, hover)
    # Applying the fix (a full-text change) clears the diagnostic.
    lines = REPLY.split("\n")
    lines[4] = lines[4] + "."
    s.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": 2}, "contentChanges": [{"text": "\n".join(lines)}]})
    diags = s.diagnostics(uri, 2)
    check(not [d for d in diags if d["code"] == "missing-period"], diags)
    symbols = s.request("textDocument/documentSymbol", doc(uri))["result"]
    check([x["name"] for x in symbols][:2] == ["cross_left(1).", "cross_straight(2)."], symbols)
    s.notify("textDocument/didClose", doc(uri))
    check(s.diagnostics(uri) == [], "closing clears the diagnostics")
    check(s.request("shutdown")["result"] is None, "shutdown")
    s.notify("exit")
    check(s.close() == 0, "exit after shutdown is 0")


@case
def definition_hover_and_prolog_fix():
    s = Server(HUMANAV)
    s.initialize({"kb": "none", "dialect": "clingo"})
    uri = "file:///w/prolog-is.lp"
    s.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "languageId": "asp", "version": 7, "text": PROLOG}})
    diags = s.diagnostics(uri, 7)
    prolog = [d for d in diags if d["code"] == "prolog-syntax"]
    check(len(prolog) == 1 and prolog[0]["range"]["start"] == {"line": 2, "character": 22}, diags)
    actions = s.request("textDocument/codeAction", {**doc(uri), "range": prolog[0]["range"], "context": {"diagnostics": prolog}})["result"]
    check(actions and actions[0]["title"] == "replace 'is' with '=' [prolog-syntax]", actions)
    text = "p(X) :- q(X).\nq(1).\nr :- p(1), q(2).\n:- r.\n"
    s.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": 8}, "contentChanges": [{"text": text}]})
    s.diagnostics(uri, 8)
    found = s.request("textDocument/definition", at(uri, 2, 12))["result"]   # q in "q(2)"
    check([l["range"]["start"]["line"] for l in found] == [1], found)
    found = s.request("textDocument/definition", at(uri, 2, 5))["result"]    # p in "p(1)"
    check([l["range"]["start"]["line"] for l in found] == [0], found)
    hover = s.request("textDocument/hover", at(uri, 2, 5))["result"]["contents"]["value"]
    check("`p/1`: defined on line 1" in hover, hover)
    symbols = s.request("textDocument/documentSymbol", doc(uri))["result"]
    check([x["detail"] for x in symbols] == ["rule", "fact", "rule", "constraint"], symbols)
    # A variable shows where the statement binds it.
    hover = s.request("textDocument/hover", at(uri, 0, 2))["result"]["contents"]["value"]    # X in p(X)
    check("variable `X`: bound by `q(X)` (line 1)" in hover, hover)
    s.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": 10},
                                         "contentChanges": [{"text": "next(Y) :- step(X), Y = X + 1.\n"}]})
    s.diagnostics(uri, 10)
    hover = s.request("textDocument/hover", at(uri, 0, 5))["result"]["contents"]["value"]    # Y in next(Y)
    check("no positive body atom of this statement binds it" in hover, hover)
    # A diagnostic id written in a comment links its page.
    s.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": 9},
                                         "contentChanges": [{"text": "% humanav-ignore(unsafe-variable)\np(X).\n"}]})
    s.diagnostics(uri, 9)
    hover = s.request("textDocument/hover", at(uri, 0, 20))["result"]["contents"]["value"]
    check("`unsafe-variable`" in hover and "unsafe-variable.md" in hover, hover)
    s.request("shutdown")
    s.notify("exit")
    check(s.close() == 0, "exit 0")


@case
def completion_and_fix_all():
    s = Server(HUMANAV)
    s.initialize()
    uri = "file:///w/rename-go-straight.md"
    text = open(os.path.join(ROOT, "tests/golden/repair/rename-go-straight.md")).read()
    s.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "languageId": "markdown", "version": 1, "text": text}})
    diags = s.diagnostics(uri, 1)
    check("undefined-predicate" in [d["code"] for d in diags], diags)
    actions = s.request("textDocument/codeAction", {**doc(uri), "range": diags[0]["range"], "context": {"diagnostics": []}})["result"]
    fix_all = [a for a in actions if a["kind"] == "source.fixAll"]
    check(len(fix_all) == 1, actions)
    edit = fix_all[0]["edit"]["changes"][uri][0]
    # What `humanav fix --kb builtin` writes: the code cut out of the reply, go_straight renamed.
    fixed = subprocess.run([HUMANAV, "fix", "--kb", "builtin", os.path.join(ROOT, "tests/golden/repair/rename-go-straight.md")],
                           capture_output=True, text=True).stdout
    check(edit["newText"] == fixed and "cross_straight(1)" in fixed, (edit, fixed))
    check(edit["range"]["start"] == {"line": 0, "character": 0}, edit)
    items = s.request("textDocument/completion", at(uri, 8, 0))["result"]["items"]
    labels = [i["label"] for i in items]
    check("cross_left" in labels and "#show" in labels, labels)
    check("turn" not in labels and "opposite" not in labels, "internal predicates are not offered")
    cross = [i for i in items if i["label"] == "take_exit"][0]
    check(cross["insertText"] == "take_exit(${1:step}, ${2:exit})" and cross["insertTextFormat"] == 2, cross)
    s.request("shutdown")
    s.notify("exit")
    check(s.close() == 0, "exit 0")


def solver_publications(s, uri, version, timeout=60):
    """The static and then the solver-backed publication of a version."""
    return s.diagnostics(uri, version, timeout), s.diagnostics(uri, version, timeout)


@case
def solver_checks_in_a_child_with_limits():
    # Horizon 1000 makes the handbook's grounding take minutes: the time limit ends it, the static
    # diagnostics stay, and the server goes on answering.
    s = Server(HUMANAV)
    s.initialize({"kb": "builtin", "horizon": 1000, "timeLimit": 1})
    uri = "file:///w/long.lp"
    s.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "version": 1, "text": ":- not cross_left(1).\n"}})
    static, solved = solver_publications(s, uri, 1)
    check(not [d for d in static if d["code"] == "solver-timeout"], static)
    check([d["code"] for d in solved if d["code"] == "solver-timeout"] == ["solver-timeout"], solved)
    check(s.request("textDocument/documentSymbol", doc(uri))["result"][0]["detail"] == "constraint", "answers after")
    s.request("shutdown")
    s.notify("exit")
    check(s.close() == 0, "exit 0")
    # A memory limit the grounding exceeds: the child ends, the server says so and lives on.
    s = Server(HUMANAV)
    reply = s.initialize({"kb": "builtin", "horizon": 1000, "timeLimit": 60, "memoryLimit": 64})
    if reply["result"]["capabilities"]["experimental"]["humanavMemoryLimit"]:
        s.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "version": 1, "text": ":- not cross_left(1).\n"}})
        static, solved = solver_publications(s, uri, 1)
        codes = [d["code"] for d in solved]
        # libclingo's std::bad_alloc comes back as [solver-error]; a child killed outright as [solver-crashed].
        check("solver-error" in codes or "solver-crashed" in codes, solved)
        check(s.request("textDocument/documentSymbol", doc(uri))["result"] != [], "answers after")
    else:
        print("  note: this build applies no memory limit (AddressSanitizer); that part is skipped")
    s.request("shutdown")
    s.notify("exit")
    check(s.close() == 0, "exit 0")
    # A change during a solver-backed run cancels it: no publication for the old version after one
    # for the new (the stale run's result is never shown).
    s = Server(HUMANAV)
    s.initialize({"kb": "builtin", "horizon": 1000, "timeLimit": 30})
    s.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "version": 1, "text": ":- not cross_left(1).\n"}})
    s.diagnostics(uri, 1)
    s.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": 2},
                                         "contentChanges": [{"text": ":- not cross_right(1).\n"}]})
    s.diagnostics(uri, 2)
    s.request("shutdown")  # answered while version 2's run may still go on
    versions = [m["params"].get("version") for m in s.notifications if m.get("method") == "textDocument/publishDiagnostics"]
    check(1 not in versions, "a stale publication of version 1: %r" % versions)
    s.notify("exit")
    check(s.close() == 0, "exit 0 (the running child is ended)")


@case
def fast_changes_end_with_the_last_version():
    s = Server(HUMANAV)
    s.initialize({"kb": "builtin"})
    uri = "file:///w/c.lp"
    s.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "languageId": "asp", "version": 0, "text": ""}})
    for version in range(1, 101):
        text = ":- not cross_left(1).\n" + ("p(X)." if version % 2 else "q(1).") + "\n"
        s.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": version}, "contentChanges": [{"text": text}]})
    s.request("textDocument/documentSymbol", doc(uri))  # a request after the burst: answered
    diags = s.diagnostics(uri, 100, timeout=60)
    check(not [d for d in diags if d["code"] == "unsafe-variable"], diags)   # version 100 has q(1).
    published = [m for m in s.notifications if m.get("method") == "textDocument/publishDiagnostics"]
    check(len(published) < 100, "debounced: %d publications for 101 versions" % len(published))
    s.request("shutdown")
    s.notify("exit")
    check(s.close() == 0, "exit 0")


@case
def requests_before_initialize_unknown_methods_bad_params():
    s = Server(HUMANAV)
    r = s.request("textDocument/hover", at("file:///x.lp", 0, 0))
    check(r["error"]["code"] == -32002, r)
    for bad in ({"dialect": "prolog"}, {"horizon": -3}, {"timeLimit": 0}, {"memoryLimit": 1}):
        r = s.request("initialize", {"initializationOptions": bad})
        check(r.get("error", {}).get("code") == -32602, (bad, r))   # refused; initialize may come again
    s.notify("textDocument/didOpen", {"textDocument": {"uri": "file:///x.lp", "text": "p(X)."}})  # dropped
    s.initialize()
    r = s.request("humanav/noSuchMethod", {})
    check(r["error"]["code"] == -32601, r)
    s.notify("humanav/noSuchNotification", {})
    r = s.request("textDocument/hover", {"textDocument": {"uri": "file:///x.lp"}})
    check(r["error"]["code"] == -32602, r)   # not open (the didOpen came before initialize)
    s.notify("textDocument/didOpen", {"textDocument": {"uri": "file:///x.lp", "text": "p(X)."}})
    r = s.request("textDocument/hover", {"textDocument": {"uri": "file:///x.lp"}})
    check(r["error"]["code"] == -32602 and "position" in r["error"]["message"], r)
    r = s.request("textDocument/hover", {"textDocument": {"uri": "file:///x.lp"}, "position": {"line": "a", "character": 0}})
    check(r["error"]["code"] == -32602, r)
    r = s.request("textDocument/hover", at("file:///x.lp", 10 ** 15, 10 ** 15))
    check("result" in r, r)
    r = s.request("textDocument/hover", at("file:///x.lp", -1, 0))
    check(r["error"]["code"] == -32602, r)
    r = s.request("initialize", {})
    check(r["error"]["code"] == -32602, r)   # twice
    s.notify("textDocument/didChange", {"textDocument": {"uri": "file:///x.lp"}, "contentChanges": "nope"})
    r = s.request("shutdown")
    check(r["result"] is None, r)
    r = s.request("textDocument/documentSymbol", doc("file:///x.lp"))
    check(r["error"]["code"] == -32600, r)   # after shutdown
    s.notify("exit")
    check(s.close() == 0, "exit 0")
    check("invalid params of 'textDocument/didChange'" in s.stderr(), "a bad notification is logged")


@case
def invalid_json_and_odd_messages():
    s = Server(HUMANAV)
    body = b"{not json"
    s.send_raw(b"Content-Length: %d\r\n\r\n%s" % (len(body), body))
    r = s.read_message(10)
    check(r["error"]["code"] == -32700 and r["id"] is None, r)
    for odd in (b"[1,2]", b"42", b'"x"', b"null", b'{"id": {"a": 1}, "method": "x"}', b'{"id": 1, "method": 5}'):
        s.send_raw(b"Content-Length: %d\r\n\r\n%s" % (len(odd), odd))
        r = s.read_message(10)
        check(r["error"]["code"] == -32600, (odd, r))
    deep = b"[" * 100000 + b"]" * 100000
    s.send_raw(b"Content-Length: %d\r\n\r\n%s" % (len(deep), deep))
    r = s.read_message(10)
    check(r["error"]["code"] == -32600 and "deeper" in r["error"]["message"], r)
    # A header in other case, and a Content-Type beside it.
    body = json.dumps({"jsonrpc": "2.0", "id": 99, "method": "initialize", "params": {}}).encode()
    s.send_raw(b"content-length: %d\r\nContent-Type: application/vscode-jsonrpc; charset=utf-8\r\n\r\n%s" % (len(body), body))
    r = s.read_message(10)
    check(r.get("id") == 99 and "capabilities" in r["result"], r)
    s.notify("exit")
    check(s.close() == 1, "exit without shutdown is 1")


def ends_cleanly(data, message, status=1):
    s = Server(HUMANAV)
    s.send_raw(data)
    code = s.close(timeout=20)
    err = s.stderr()
    check(code == status, "exit %s (wanted %s) after %r" % (code, status, data[:60]))
    check(message in err, "stderr %r lacks %r" % (err, message))


@case
def truncated_header():
    ends_cleanly(b"Content-Length: 10\r\nContent-Ty", "the input ended inside a header block")


@case
def body_shorter_than_content_length():
    ends_cleanly(b"Content-Length: 1000\r\n\r\n{\"jsonrpc\"", "the input ended after 10 of the 1000 bytes")


@case
def no_content_length():
    ends_cleanly(b"Content-Type: x\r\n\r\n{}", "a header block without Content-Length")


@case
def content_length_not_a_number():
    ends_cleanly(b"Content-Length: 12abc\r\n\r\n{}", "Content-Length is not a number")


@case
def content_length_over_the_limit():
    ends_cleanly(b"Content-Length: 99999999999999999\r\n\r\n{}", "is over the limit")


@case
def endless_header():
    ends_cleanly(b"X" * 100000, "a header block longer than")


@case
def client_leaves_without_a_word():
    ends_cleanly(b"", "the client closed the connection without shutdown")


@case
def huge_and_binary_documents():
    s = Server(HUMANAV)
    s.initialize()
    big = "p(1).\n" * (50 * 1024 * 1024 // 6)
    started = time.monotonic()
    s.notify("textDocument/didOpen", {"textDocument": {"uri": "file:///big.lp", "version": 1, "text": big}})
    diags = s.diagnostics("file:///big.lp", 1, timeout=120)
    check(len(diags) == 1 and diags[0]["code"] == "limit-exceeded" and "run 'humanav check'" in diags[0]["message"], diags)
    r = s.request("textDocument/documentSymbol", doc("file:///big.lp"), timeout=60)
    check(r["result"] == [], r)
    print("  50 MB document answered in %.1f s" % (time.monotonic() - started))
    binary = "p(\x00).\n\udcff".encode("utf-8", "surrogateescape").decode("latin-1") + "é€😀\x7f\n:- q(X)"
    s.notify("textDocument/didOpen", {"textDocument": {"uri": "file:///bin.lp", "version": 1, "text": binary}})
    diags = s.diagnostics("file:///bin.lp", 1)
    check(diags, "diagnostics for a binary document")
    s.request("shutdown")
    s.notify("exit")
    check(s.close(timeout=60) == 0, "exit 0")


@case
def client_stops_reading():
    s = Server(HUMANAV)
    s.initialize()
    s.proc.stdout.close()
    for i in range(50):
        s.notify("textDocument/didOpen", {"textDocument": {"uri": "file:///%d.lp" % i, "text": "p(X)."}})
    code = s.close(timeout=20)
    check(code == 1, "exit %s when nobody reads" % code)


if failures:
    print("%d failure(s)" % len(failures))
    sys.exit(1)
print("lsp: all passed")
