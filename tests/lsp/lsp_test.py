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


CREATES = {"workspace": {"workspaceEdit": {"documentChanges": True, "resourceOperations": ["create", "rename"]}},
           "textDocument": {"codeAction": {"disabledSupport": True}}}


def initialize_with(s, capabilities, options=None):
    reply = s.request("initialize", {"processId": os.getpid(), "rootUri": None, "capabilities": capabilities,
                                     "initializationOptions": options or {}})
    s.notify("initialized", {})
    return reply


def emitted(path, target):
    run = subprocess.run([HUMANAV, "emit", "--to", target, path], capture_output=True, text=True)
    return run.stdout


def whole(text):
    lines = text.split("\n")
    return {"start": {"line": 0, "character": 0}, "end": {"line": len(lines) - 1, "character": len(lines[-1])}}


@case
def emit_as_clingo_and_dlv():
    import tempfile
    work = tempfile.mkdtemp()
    path = os.path.join(work, "rules.lp")
    text = "% the car turns left at 1\n:- not cross_left(1).\n#show cross_left/1. % what is shown\n"
    open(path, "w").write(text)
    open(os.path.join(work, "rules.clingo.lp"), "w").write("% a file of the user's\n")  # taken: -2
    uri = "file://" + path
    s = Server(HUMANAV)
    caps = initialize_with(s, CREATES)["result"]["capabilities"]
    check("source.emit.clingo" in caps["codeActionProvider"]["codeActionKinds"], caps)
    s.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "version": 1, "text": text}})
    s.diagnostics(uri, 1)
    actions = s.request("textDocument/codeAction", {**doc(uri), "range": whole(""), "context": {"diagnostics": []}})["result"]
    by_kind = {a["kind"]: a for a in actions}
    check(set(by_kind) == {"source.emit.clingo", "source.emit.dlv"}, actions)
    for kind, target, name in (("source.emit.clingo", "clingo", "rules.clingo-2.lp"), ("source.emit.dlv", "dlv", "rules.dlv.dl")):
        action = by_kind[kind]
        create, edit = action["edit"]["documentChanges"]
        new_uri = "file://" + os.path.join(work, name)
        check(create == {"kind": "create", "uri": new_uri, "options": {"overwrite": False, "ignoreIfExists": True}}, create)
        check(edit["textDocument"] == {"uri": new_uri, "version": None}, edit)
        # The same text as `humanav emit --to D` prints, comments kept.
        want = emitted(path, target)
        check(want and edit["edits"][0]["newText"] == want, (edit, want))
        check("% the car turns left at 1" in want, want)
    check("-filter=cross_left" in by_kind["source.emit.dlv"]["title"], by_kind["source.emit.dlv"]["title"])
    # context.only: what was asked for alone.
    only = s.request("textDocument/codeAction", {**doc(uri), "range": whole(""),
                                                 "context": {"diagnostics": [], "only": ["source.emit.dlv"]}})["result"]
    check([a["kind"] for a in only] == ["source.emit.dlv"], only)
    only = s.request("textDocument/codeAction", {**doc(uri), "range": whole(""), "context": {"diagnostics": [], "only": ["quickfix"]}})["result"]
    check(only == [], only)
    # A document with an error: the actions are there, disabled with the reason.
    s.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": 2}, "contentChanges": [{"text": ":- not cross_left(1)\n"}]})
    s.diagnostics(uri, 2)
    actions = s.request("textDocument/codeAction", {**doc(uri), "range": whole(""), "context": {"diagnostics": [], "only": ["source"]}})["result"]
    disabled = [a for a in actions if a["kind"].startswith("source.emit")]
    check(len(disabled) == 2 and all("disabled" in a and "edit" not in a for a in disabled), actions)
    check("1:" in disabled[0]["disabled"]["reason"], disabled)
    s.request("shutdown")
    s.notify("exit")
    check(s.close() == 0, "exit 0")
    # A client that cannot create files: the emitted program replaces the document's text; a client
    # without disabledSupport gets no action for a document with an error.
    s = Server(HUMANAV)
    s.initialize()
    s.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "version": 1, "text": text}})
    s.diagnostics(uri, 1)
    actions = s.request("textDocument/codeAction", {**doc(uri), "range": whole(""), "context": {"diagnostics": []}})["result"]
    clingo = [a for a in actions if a["kind"] == "source.emit.clingo"][0]
    check("replaces this document's text" in clingo["title"], clingo)
    check(clingo["edit"]["changes"][uri] == [{"range": whole(text), "newText": emitted(path, "clingo")}], clingo)
    s.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": 2}, "contentChanges": [{"text": ":- not cross_left(1)\n"}]})
    s.diagnostics(uri, 2)
    actions = s.request("textDocument/codeAction", {**doc(uri), "range": whole(""), "context": {"diagnostics": []}})["result"]
    check(not [a for a in actions if a["kind"].startswith("source.emit")], actions)
    s.request("shutdown")
    s.notify("exit")
    check(s.close() == 0, "exit 0")
    # resourceOperations with "create" and no documentChanges (Neovim 0.7): a new document;
    # documentChanges false: the full-document alternative.
    for workspace_edit, creates in (({"resourceOperations": ["create"]}, True),
                                    ({"documentChanges": False, "resourceOperations": ["create"]}, False)):
        s = Server(HUMANAV)
        initialize_with(s, {"workspace": {"workspaceEdit": workspace_edit}})
        s.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "version": 1, "text": text}})
        s.diagnostics(uri, 1)
        actions = s.request("textDocument/codeAction", {**doc(uri), "range": whole(""), "context": {"diagnostics": [], "only": ["source.emit.clingo"]}})["result"]
        check(len(actions) == 1 and ("documentChanges" in actions[0]["edit"]) == creates, (workspace_edit, actions))
        s.request("shutdown")
        s.notify("exit")
        check(s.close() == 0, "exit 0")
    s = Server(HUMANAV)
    s.initialize()
    # An LLM reply: its code, as `emit` cuts it out.
    reply_uri = "file://" + os.path.join(ROOT, "tests/golden/repair/rename-go-straight.md")
    s.notify("textDocument/didOpen", {"textDocument": {"uri": reply_uri, "version": 1,
                                                        "text": open(reply_uri[len("file://"):]).read()}})
    s.diagnostics(reply_uri, 1)
    actions = s.request("textDocument/codeAction", {**doc(reply_uri), "range": whole(""), "context": {"diagnostics": [], "only": ["source.emit"]}})["result"]
    want = emitted(reply_uri[len("file://"):], "dlv")
    check([a["edit"]["changes"][reply_uri][0]["newText"] for a in actions if a["kind"] == "source.emit.dlv"] == [want], (actions, want))
    s.request("shutdown")
    s.notify("exit")
    check(s.close() == 0, "exit 0")


def apply_edits(text, edits):
    """The text after non-overlapping edits (ASCII positions)."""
    starts = [0] + [i + 1 for i, c in enumerate(text) if c == "\n"]
    offset = lambda p: min(starts[p["line"]] + p["character"], len(text)) if p["line"] < len(starts) else len(text)  # noqa: E731
    for e in sorted(edits, key=lambda e: offset(e["range"]["start"]), reverse=True):
        text = text[:offset(e["range"]["start"])] + e["newText"] + text[offset(e["range"]["end"]):]
    return text


def format_request(s, uri):
    return s.request("textDocument/formatting", {**doc(uri), "options": {"tabSize": 2, "insertSpaces": True}})


@case
def formatting_keeps_comments_or_refuses():
    s = Server(HUMANAV)
    s.initialize({"kb": "none"})
    uri = "file:///w/format.lp"
    text = ("% a rule with its comment\np(X):-q(X),   not r(X).   % why\n\nq(1..3).\n"
            "#show p/1.\n% the last comment\n")
    s.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "version": 1, "text": text}})
    s.diagnostics(uri, 1)
    r = format_request(s, uri)
    edits = r["result"]
    # One edit over the lines that change: the unchanged first line is left out of it.
    check(len(edits) == 1 and edits[0]["range"]["start"] == {"line": 1, "character": 0}, r)
    formatted = apply_edits(text, edits)
    path = os.path.join(__import__("tempfile").mkdtemp(), "format.lp")
    open(path, "w").write(text)
    check(formatted == emitted(path, "clingo"), (formatted, emitted(path, "clingo")))
    for comment in ("% a rule with its comment", "% why", "% the last comment"):
        check(comment in formatted, (comment, formatted))
    check("p(X) :- q(X), not r(X)." in formatted and "#show p/1." in formatted, formatted)
    # Formatting the formatted text changes nothing.
    s.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": 2}, "contentChanges": [{"text": formatted}]})
    s.diagnostics(uri, 2)
    check(format_request(s, uri)["result"] == [], "formatting is idempotent")
    # A DLV file stays DLV.
    dlv = "% DLV\n#maxint = 5.\np(X) :- #int(X),X<3. % small\n"
    s.notify("textDocument/didOpen", {"textDocument": {"uri": "file:///w/f.dl", "version": 1, "text": dlv}})
    s.diagnostics("file:///w/f.dl", 1)
    edits = format_request(s, "file:///w/f.dl")["result"]
    out = apply_edits(dlv, edits)
    check("#int(X)" in out and "#maxint" in out and "% small" in out and "% DLV" in out, out)
    # A comment the emitter drops (a clingo block comment): refused, the reason said and logged.
    block = "a.\n%* a block\n   comment *%\nb :- a.\n"
    s.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": 3}, "contentChanges": [{"text": block}]})
    s.diagnostics(uri, 3)
    r = format_request(s, uri)
    check(r.get("error", {}).get("code") == -32803 and "a block comment" in r["error"]["message"], r)
    # Errors: what does not parse would go.
    s.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": 4}, "contentChanges": [{"text": "% c\na :- b\nc.\n"}]})
    s.diagnostics(uri, 4)
    r = format_request(s, uri)
    check(r.get("error", {}).get("code") == -32803 and "errors" in r["error"]["message"], r)
    # An LLM reply: its prose would go.
    lines = REPLY.split("\n")
    lines[4] += "."   # without its error
    s.notify("textDocument/didOpen", {"textDocument": {"uri": "file:///w/r.md", "version": 1, "text": "\n".join(lines)}})
    s.diagnostics("file:///w/r.md", 1)
    r = format_request(s, "file:///w/r.md")
    check(r.get("error", {}).get("code") == -32803 and "LLM reply" in r["error"]["message"], r)
    # 100 000 comments (3 MB, under the document limit): answered (each comment is looked for once;
    # one search per comment over the whole text took 21 s), already formatted.
    many = "".join("p(%d). %% comment number %d\n" % (i, i) for i in range(100000))
    s.notify("textDocument/didOpen", {"textDocument": {"uri": "file:///w/many.lp", "version": 1, "text": many}})
    s.diagnostics("file:///w/many.lp", 1, timeout=60)
    r = s.request("textDocument/formatting", {**doc("file:///w/many.lp"), "options": {}}, timeout=60)
    check(r.get("result") == [], str(r)[:300])
    # Not open; no textDocument.
    r = format_request(s, "file:///w/never-opened.lp")
    check(r.get("error", {}).get("code") == -32602 and "not open" in r["error"]["message"], r)
    r = s.request("textDocument/formatting", {})
    check(r.get("error", {}).get("code") == -32602, r)
    s.request("shutdown")
    s.notify("exit")
    check(s.close() == 0, "exit 0")
    check("formatting refused" in s.stderr(), "a refusal is logged")


HANDBOOK = os.path.abspath(os.path.join(ROOT, "kb/handbook.dl"))


def text_at(path, location):
    lines = open(path).read().split("\n")
    start, end = location["range"]["start"], location["range"]["end"]
    check(start["line"] == end["line"], location)
    return lines[start["line"]][start["character"]:end["character"]]


@case
def references_definition_and_hover_into_the_handbook():
    s = Server(HUMANAV)
    s.initialize({"kb": "builtin"})
    uri = "file:///w/refs.lp"
    text = ":- cross_left(1), cross_right(2).\nmine(T) :- cross_left(T).\n:- mine(3).\n"
    s.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "version": 1, "text": text}})
    s.diagnostics(uri, 1)
    refs = s.request("textDocument/references", {**at(uri, 0, 5), "context": {"includeDeclaration": True}})["result"]
    here = [l for l in refs if l["uri"] == uri]
    there = [l for l in refs if l["uri"] != uri]
    check([l["range"]["start"]["line"] for l in here] == [0, 1], here)
    check(there and all(l["uri"] == "file://" + HANDBOOK for l in there), there)
    check(all(text_at(HANDBOOK, l).startswith("cross_left(") for l in there), [text_at(HANDBOOK, l) for l in there])
    # Without declarations: the handbook's heads go.
    uses = s.request("textDocument/references", {**at(uri, 0, 5), "context": {"includeDeclaration": False}})["result"]
    check(0 < len(uses) < len(refs), (uses, refs))
    # A predicate of the file: the file only.
    refs = s.request("textDocument/references", {**at(uri, 2, 4), "context": {"includeDeclaration": True}})["result"]
    check([(l["uri"], l["range"]["start"]["line"]) for l in refs] == [(uri, 1), (uri, 2)], refs)
    # Definition of a KB predicate: its rules in the handbook.
    found = s.request("textDocument/definition", at(uri, 0, 5))["result"]
    check(found and all(l["uri"] == "file://" + HANDBOOK for l in found), found)
    check(all(text_at(HANDBOOK, l).startswith("cross_left(") for l in found), found)
    # Hover shows the handbook rules that define it, their text as in the handbook.
    hover = s.request("textDocument/hover", at(uri, 0, 22))["result"]["contents"]["value"]   # cross_right
    check("of kb/handbook.dl define" in hover and "```asp" in hover, hover)
    handbook_text = " ".join(open(HANDBOOK).read().split())
    rules = hover.split("```asp\n")[1].split("```")[0].strip().split("\n")
    check(rules and all(r in handbook_text for r in rules), rules)
    # Hostile: past the end, a negative position, a document not open.
    r = s.request("textDocument/references", {**at(uri, 10 ** 9, 10 ** 9), "context": {"includeDeclaration": True}})
    check(r.get("result", "missing") is None, r)
    r = s.request("textDocument/references", {**at(uri, 0, -1), "context": {"includeDeclaration": True}})
    check(r.get("error", {}).get("code") == -32602, r)
    r = s.request("textDocument/references", {**at("file:///w/nope.lp", 0, 0), "context": {}})
    check(r.get("error", {}).get("code") == -32602, r)
    r = s.request("textDocument/references", {**at(uri, 0, 5), "context": "x"})
    check(isinstance(r.get("result"), list), r)
    s.request("shutdown")
    s.notify("exit")
    check(s.close() == 0, "exit 0")
    # A knowledge-base file: locations in that file.
    import tempfile
    kb_file = os.path.join(tempfile.mkdtemp(), "my kb.dl")
    open(kb_file, "w").write("step(1..3).\n% mine\ncross_left(T) :- step(T), not cross_right(T).\ncross_right(T) :- step(T), not cross_left(T).\n")
    s = Server(HUMANAV)
    s.initialize({"kb": kb_file})
    s.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "version": 1, "text": text}})
    s.diagnostics(uri, 1)
    found = s.request("textDocument/definition", at(uri, 0, 5))["result"]
    check([(l["uri"], l["range"]["start"]["line"]) for l in found] == [("file://" + kb_file.replace(" ", "%20"), 2)], found)
    hover = s.request("textDocument/hover", at(uri, 0, 5))["result"]["contents"]["value"]
    check("cross_left(T) :- step(T), not cross_right(T)." in hover and "(line 3)" in hover, hover)
    s.request("shutdown")
    s.notify("exit")
    check(s.close() == 0, "exit 0")
    # Without a knowledge base: the file alone, and no rules in the hover.
    s = Server(HUMANAV)
    s.initialize({"kb": "none"})
    s.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "version": 1, "text": text}})
    s.diagnostics(uri, 1)
    refs = s.request("textDocument/references", {**at(uri, 0, 5), "context": {"includeDeclaration": True}})["result"]
    check(all(l["uri"] == uri for l in refs), refs)
    s.request("shutdown")
    s.notify("exit")
    check(s.close() == 0, "exit 0")


@case
def completion_of_landmarks_from_the_scenario():
    scenario = os.path.join(ROOT, "examples/scenarios/landmark.jsonl")
    s = Server(HUMANAV)
    s.initialize({"kb": "builtin", "scenario": scenario})
    uri = "file:///w/landmark.lp"
    text = ":- after_landmark(T, ), cross_left(T).\n:- blocked(2, ).\n:- cross_left(\n"
    s.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "version": 1, "text": text}})
    s.diagnostics(uri, 1)
    items = s.request("textDocument/completion", at(uri, 0, 21))["result"]["items"]
    check([i["label"] for i in items] == ["gas_station"], items)
    items = s.request("textDocument/completion", {**at(uri, 0, 21), "context": {"triggerKind": 2, "triggerCharacter": ","}})["result"]["items"]
    check([i["label"] for i in items] == ["gas_station"], items)
    # An enumerated sort offers its constants; '(' before a step offers nothing.
    items = s.request("textDocument/completion", at(uri, 1, 14))["result"]["items"]
    check({"left", "straight", "right"} <= {i["label"] for i in items}, items)
    items = s.request("textDocument/completion", {**at(uri, 2, 14), "context": {"triggerKind": 2, "triggerCharacter": "("}})["result"]["items"]
    check(items == [], items)
    # Outside an argument: the predicates.
    items = s.request("textDocument/completion", at(uri, 2, 0))["result"]["items"]
    check("cross_left" in [i["label"] for i in items], "predicates outside an argument")
    s.request("shutdown")
    s.notify("exit")
    check(s.close() == 0, "exit 0")
    # A scenario that cannot be read: initialize is refused and may come again.
    s = Server(HUMANAV)
    for bad in ("/nonexistent/scenario.jsonl", ROOT, 5, ["a", 3], "/dev/zero", "/proc/self/status",
                os.path.join(ROOT, "tests/lsp/lsp_test.py")):
        r = s.request("initialize", {"initializationOptions": {"scenario": bad}})
        check(r.get("error", {}).get("code") == -32602, (bad, r))
    check("capabilities" in s.initialize({"scenario": [scenario]})["result"], "initialize after")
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
    r = s.request("textDocument/formatting", {**doc("file:///big.lp"), "options": {}}, timeout=60)
    check(r.get("error", {}).get("code") == -32803 and "bytes" in r["error"]["message"], r)
    r = s.request("textDocument/references", {**at("file:///big.lp", 5, 0), "context": {"includeDeclaration": True}}, timeout=60)
    check(r.get("result", "missing") is None, r)
    r = s.request("textDocument/codeAction", {**doc("file:///big.lp"), "range": whole(""), "context": {"diagnostics": []}}, timeout=60)
    check(r.get("result") == [], r)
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
