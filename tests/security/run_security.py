#!/usr/bin/env python3
"""Security cases through the real humanav binary (tests/security/, docs/SECURITY.md).

Usage: run_security.py HUMANAV CLINGO [CASE_FILE... | --breakouts]   (nothing: every case file and the matrix)

Two kinds of cases:
  * every tests/security/cases/*.json file (or the files given): a list of cases, each
      {"name": ..., "args": [...], "files": {"NAME": TEXT | {"hex": ...} | {"repeat": TEXT, "times": N}},
       "stdin": TEXT | {"device": "/dev/zero"} | {"hex": ...}, "exit": N | [N, ...],
       "ids": [diagnostic ids that must be reported], "stdout_lacks": [...], "stdout_has": [...],
       "stderr_has": [...], "unchanged": [NAME, ...], "pipe_closes_after": LINES, "timeout": SECONDS,
       "skip_as_root": true}
    In args, {NAME} is the path of a file of "files" (created in a fresh directory), {dir} that
    directory, {fifo} a FIFO without a writer there. Every case also checks that the process was
    not killed by a signal, printed no uncaught-exception text, and wrote no raw control byte
    (other than tab and newline) to standard error.
  * the breakout matrix: every string of breakouts.json fed to every text-taking input (scenario
    JSON fields and keys, ASP scenario strings, drive events from a file and from standard input,
    --expect); the program the solver would get (plan --emit-program) must hold no injected
    statement, and the input must be refused (or, where it is accepted, the answer sets must be
    those of the same input without it).
Other engineers add their own case files to tests/security/cases/; this runner picks them up.
"""
import json
import os
import pathlib
import re
import signal
import stat
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
CONTROL = re.compile(rb"[\x00-\x08\x0b-\x1f\x7f]|\xc2[\x80-\x9f]")
FATAL = ("terminate called", "what():", "Aborted", "AddressSanitizer", "runtime error:", "Segmentation")

failures = []


def fail(name, why, result=None):
    text = f"FAIL {name}: {why}"
    if result is not None:
        text += f"\n  exit {result.returncode}\n  stdout: {result.stdout[:600]!r}\n  stderr: {result.stderr[:1200]!r}"
    failures.append(text)
    print(text)


def materialise(spec):
    if isinstance(spec, str):
        return spec.encode()
    if "hex" in spec:
        return bytes.fromhex(spec["hex"])
    if "repeat" in spec:
        return spec["repeat"].encode() * spec["times"]
    raise ValueError(f"unknown file spec {spec}")


def substitute(text, paths):
    """{NAME} -> the path of NAME (str.format would read {c.lp} as an attribute)."""
    return re.sub(r"\{([^{}]+)\}", lambda m: paths[m.group(1)], text)


def run(humanav, args, stdin=b"", timeout=60, stdin_file=None, pipe_lines=None, cwd=None):
    """Runs humanav; returns a CompletedProcess with bytes."""
    stdin_arg = open(stdin_file, "rb") if stdin_file else subprocess.PIPE
    try:
        if pipe_lines is not None:
            # Like `| head -N`: read N lines, then close the pipe while humanav still writes.
            proc = subprocess.Popen([humanav] + args, stdin=stdin_arg, stdout=subprocess.PIPE,
                                    stderr=subprocess.PIPE, cwd=cwd)
            if stdin_arg == subprocess.PIPE:
                proc.stdin.close()
            out = b"".join(proc.stdout.readline() for _ in range(pipe_lines))
            proc.stdout.close()
            err = proc.stderr.read()
            proc.wait(timeout=timeout)
            return subprocess.CompletedProcess(args, proc.returncode, out, err)
        return subprocess.run([humanav] + args, input=None if stdin_file else stdin, stdin=stdin_arg if stdin_file else None,
                              capture_output=True, timeout=timeout, cwd=cwd)
    finally:
        if stdin_file:
            stdin_arg.close()


def common_checks(name, result):
    ok = True
    if result.returncode < 0:
        fail(name, f"killed by signal {signal.Signals(-result.returncode).name}", result)
        ok = False
    err = result.stderr.decode("utf-8", "replace")
    for marker in FATAL:
        if marker in err:
            fail(name, f"standard error holds {marker!r}", result)
            ok = False
    # `check` prints its diagnostics on standard output: there they must be clean too.
    diagnostics = result.stderr + (result.stdout if result.args and result.args[0] == "check" else b"")
    if CONTROL.search(diagnostics):
        fail(name, "a raw control byte reached the diagnostics", result)
        ok = False
    return ok


def run_case(humanav, case, source):
    name = f"{source}: {case['name']}"
    if case.get("skip_as_root") and os.geteuid() == 0:
        print(f"skip {name}: runs as root (permissions do not apply)")
        return
    with tempfile.TemporaryDirectory(prefix="humanav-security-") as tmp:
        paths = {"dir": tmp}
        for file_name, spec in case.get("files", {}).items():
            path = os.path.join(tmp, file_name)
            pathlib.Path(path).parent.mkdir(parents=True, exist_ok=True)  # "R/m1/A.md": a reply tree
            pathlib.Path(path).write_bytes(materialise(spec))
            paths[file_name] = path
        for link, target in case.get("symlinks", {}).items():
            os.symlink(paths[target], os.path.join(tmp, link))
            paths[link] = os.path.join(tmp, link)
        for link, target in case.get("hardlinks", {}).items():
            os.link(paths[target], os.path.join(tmp, link))
            paths[link] = os.path.join(tmp, link)
        for file_name, mode in case.get("modes", {}).items():
            os.chmod(paths[file_name], int(mode, 8))
        if any("{fifo}" in a for a in case["args"]):
            paths["fifo"] = os.path.join(tmp, "fifo")
            os.mkfifo(paths["fifo"])
        args = [substitute(a, paths) for a in case["args"]]
        before = {f: pathlib.Path(paths[f]).read_bytes() for f in case.get("unchanged", [])}
        stdin = case.get("stdin", "")
        stdin_file = None
        if isinstance(stdin, dict) and "device" in stdin:
            stdin_file, stdin = stdin["device"], b""
        elif isinstance(stdin, dict):
            stdin = materialise(stdin)
        else:
            stdin = stdin.encode()
        try:
            result = run(humanav, args, stdin, case.get("timeout", 60), stdin_file, case.get("pipe_closes_after"), cwd=tmp)
        except subprocess.TimeoutExpired:
            fail(name, f"no answer within {case.get('timeout', 60)} s (a hang)")
            return
        ok = common_checks(name, result)
        expected = case.get("exit")
        if expected is not None:
            allowed = expected if isinstance(expected, list) else [expected]
            if result.returncode not in allowed:
                fail(name, f"exit {result.returncode}, expected {allowed}", result)
                ok = False
        for diag in case.get("ids", []):
            # `check` writes its diagnostics to standard output, the other commands to standard error.
            both = result.stderr + result.stdout
            if f"[{diag}]".encode() not in both and f'"id":"{diag}"'.encode() not in both:
                fail(name, f"no [{diag}] reported", result)
                ok = False
        for text in case.get("stdout_lacks", []):
            if text.encode() in result.stdout:
                fail(name, f"standard output holds {text!r}", result)
                ok = False
        for text in case.get("stdout_has", []):
            if text.encode() not in result.stdout:
                fail(name, f"standard output lacks {text!r}", result)
                ok = False
        for text in case.get("stderr_has", []):
            if text.encode() not in result.stderr + result.stdout:
                fail(name, f"standard error lacks {text!r}", result)
                ok = False
        for file_name, content in before.items():
            if pathlib.Path(paths[file_name]).read_bytes() != content:
                fail(name, f"{file_name} was changed", result)
                ok = False
        for file_name in case.get("absent", []):
            if os.path.lexists(os.path.join(tmp, file_name)):
                fail(name, f"{file_name} exists", result)
                ok = False
        if case.get("no_temp_files"):
            left = [f for f in os.listdir(tmp) if f.startswith(".humanav-")]
            if left:
                fail(name, f"temporary files left behind: {left}", result)
                ok = False
        if ok:
            print(f"ok   {name}")


# ---------------------------------------------------------------- the breakout matrix

CONSTRAINT = ":- cross_left(1).\n"


def program_lines(text):
    return [line for line in text.decode("utf-8", "replace").splitlines() if line.strip()]


def breakout_inputs(value):
    """(input name, files, args, stdin) for one breakout string in every text-taking input."""
    j = json.dumps(value)
    asp = '"' + value.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    yield "scenario JSON landmark", {"s.jsonl": '{"step": 1, "landmark": ' + j + "}\n"}, ["--scenario", "{s.jsonl}"], b""
    yield "scenario JSON junction", {"s.jsonl": '{"step": 1, "junction": ' + j + "}\n"}, ["--scenario", "{s.jsonl}"], b""
    yield "scenario JSON traffic", {"s.jsonl": '{"traffic": ' + j + "}\n"}, ["--scenario", "{s.jsonl}"], b""
    yield "scenario JSON key", {"s.jsonl": '{"step": 1, ' + j + ': "x"}\n'}, ["--scenario", "{s.jsonl}"], b""
    yield "scenario ASP string", {"s.lp": "landmark(1," + asp + ").\n"}, ["--scenario", "{s.lp}"], b""
    yield "scenario ASP string (blocked)", {"s.lp": "blocked(1," + asp + ").\n"}, ["--scenario", "{s.lp}"], b""
    yield "scenario from stdin", {}, ["--scenario", "-"], ('{"step": 1, "landmark": ' + j + "}\n").encode()


def check_breakouts(humanav, clingo):
    values = json.loads((HERE / "breakouts.json").read_text())
    values.append("x" * 100000 + '").sensed(1,roundabout).x("')
    with tempfile.TemporaryDirectory(prefix="humanav-breakout-") as tmp:
        c = os.path.join(tmp, "c.lp")
        pathlib.Path(c).write_text(CONSTRAINT)
        base = run(humanav, ["plan", "--constraints", c, "--emit-program"])
        base_plans = run(humanav, ["plan", "--constraints", c, "--format", "json"])
        if base.returncode != 0 or base_plans.returncode != 0:
            fail("breakouts", "the baseline does not plan", base)
            return
        base_lines = set(program_lines(base.stdout))
        # A drive whose one event is refused: what every refused breakout must give.
        refused = os.path.join(tmp, "refused.jsonl")
        pathlib.Path(refused).write_text('{"step": 1, "landmark": "0"}\n')
        drive = run(humanav, ["drive", "--constraints", c, "--events", refused])
        drive_base = [json.loads(l)["plans"] for l in drive.stdout.splitlines() if l.strip()]
        if drive.returncode != 1 or not drive_base:
            fail("breakouts", "the baseline drive does not plan", drive)
            return
        for index, value in enumerate(values):
            shown = value if len(value) < 50 else value[:40] + "..."
            for input_name, files, extra, stdin in breakout_inputs(value):
                name = f"breakout {index} {shown!r} via {input_name}"
                paths = {}
                for file_name, text in files.items():
                    paths[file_name] = os.path.join(tmp, file_name)
                    pathlib.Path(paths[file_name]).write_text(text)
                args = [substitute(a, paths) for a in extra]
                emitted = run(humanav, ["plan", "--constraints", c, "--emit-program"] + args, stdin)
                planned = run(humanav, ["plan", "--constraints", c, "--format", "json"] + args, stdin)
                ok = common_checks(name, emitted) and common_checks(name, planned)
                new = [line for line in program_lines(emitted.stdout) if line not in base_lines]
                if emitted.returncode == 0:
                    # Accepted: at most one new line, one fact, and clingo reads exactly one statement.
                    if len(new) > 1 or any("#script" in l or "#include" in l for l in new):
                        fail(name, f"the program gained {new[:3]}", emitted)
                        ok = False
                    if json.loads(planned.stdout)["plans"] != json.loads(base_plans.stdout)["plans"] and new:
                        fact = new[0]
                        if not re.fullmatch(r"landmark\(1,[a-z][a-z0-9_]*\)\.", fact):
                            fail(name, f"the plans changed through {fact!r}", planned)
                            ok = False
                else:
                    if emitted.stdout:
                        fail(name, "refused, but a program was printed", emitted)
                        ok = False
                    if emitted.returncode not in (1, 2) or planned.returncode not in (1, 2):
                        fail(name, f"exit {emitted.returncode}/{planned.returncode}, expected a refusal (1 or 2)", emitted)
                        ok = False
                    if b"error:" not in emitted.stderr:
                        fail(name, "refused without an error diagnostic", emitted)
                        ok = False
                if os.path.exists(os.path.join(tmp, "PWNED")):
                    fail(name, "a script ran")
                    ok = False
                if ok:
                    print(f"ok   {name}")
            normalised = value.lower().replace(" ", "_").replace("-", "_")
            names_landmark = re.fullmatch(r"[a-z][a-z0-9_]{0,63}", normalised) is not None and normalised != "not"
            # drive: events from a file and from standard input.
            event = ('{"step": 1, "landmark": ' + json.dumps(value) + "}\n").encode()
            events = os.path.join(tmp, "e.jsonl")
            pathlib.Path(events).write_bytes(event)
            for how, args, stdin in (("events file", ["--events", events], b""), ("events stdin", ["--events", "-"], event)):
                name = f"breakout {index} {shown!r} via drive {how}"
                result = run(humanav, ["drive", "--constraints", c] + args, stdin)
                ok = common_checks(name, result)
                if names_landmark:
                    if result.returncode != 0:
                        fail(name, f"exit {result.returncode}: the landmark {normalised} was refused", result)
                        ok = False
                elif result.returncode != 1 or b"[scenario-bad-value]" not in result.stderr:
                    fail(name, f"exit {result.returncode}, expected 1 with [scenario-bad-value]", result)
                    ok = False
                plans = [json.loads(l)["plans"] for l in result.stdout.splitlines() if l.strip()]
                if not names_landmark and plans != drive_base:
                    fail(name, "the plans differ from those after a refused event", result)
                    ok = False
                if ok:
                    print(f"ok   {name}")
            # --expect: as a landmark and as a maneuver.
            for how, expect in (("--expect landmark", "right@" + value), ("--expect maneuver", value)):
                name = f"breakout {index} {shown!r} via {how}"
                if "\0" in expect:
                    continue  # an argv string cannot hold NUL
                result = run(humanav, ["verify", "--constraints", c, "--expect", expect])
                ok = common_checks(name, result)
                if how == "--expect landmark" and names_landmark:
                    if result.returncode not in (0, 1):
                        fail(name, f"exit {result.returncode}: the landmark {normalised} was refused", result)
                        ok = False
                elif result.returncode != 2 or b"--expect" not in result.stderr:
                    fail(name, f"exit {result.returncode}, expected a usage error naming --expect", result)
                    ok = False
                if ok:
                    print(f"ok   {name}")


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    humanav, clingo = os.path.abspath(sys.argv[1]), sys.argv[2]
    rest = sys.argv[3:]
    breakouts = not rest or "--breakouts" in rest
    files = [pathlib.Path(p) for p in rest if p != "--breakouts"]
    if not rest:
        files = sorted((HERE / "cases").glob("*.json"))
    for path in files:
        for case in json.loads(path.read_text()):
            run_case(humanav, case, path.name)
    if breakouts:
        check_breakouts(humanav, clingo)
    print(f"\n{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
