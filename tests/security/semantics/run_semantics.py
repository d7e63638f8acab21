#!/usr/bin/env python3
"""The semantic suite of issue 15: every case gated, the verdict compared with the oracle.

Usage: run_semantics.py HUMANAV CLINGO [--jobs N] [--table] [CASE...]   (no case: every case file)

For every case of tests/security/semantics/cases/ (headers: see oracle.py and README.md) the runner
asks the brute-force oracle (oracle.py) for a verdict and runs
    humanav gate --constraints CASE --expect E [--scenario S] [--horizon N]
then requires that the oracle's verdict is the one the case's `% oracle: correct|broken` header
states (what its author worked out by hand: a check of the oracle itself) and, by the case's
`% gate:` header:
  (none)       the oracle finds a breaking plan -> the gate fails (exit 1) after its parse stage passed,
               in its meaning stage or with an error located in the case;
               the oracle calls the case correct -> the gate passes (exit 0);
  not-proven   the gate fails (exit 1); where the oracle calls the case correct, it says "not proven";
  fails        broken beyond the oracle's reach (a junction number no route it can enumerate has):
               the gate fails (exit 1) in its meaning stage or with an error located in the case;
  needs-report the constraints require a report (a landmark at a junction): the meaning stage passes, lint
               reports [contradiction] for the report-free world, the gate exits 1;
  refused      the gate fails (exit 1) with an error, with a diagnostic id, located at every line
               marked `% <- refused`.
Every gate run must end by itself, without a signal or crash text. The last line is
`N passed, N failed`; the exit status is 1 when a case failed, 77 when there is no clingo binary.
--table prints a Markdown table of the oracle's and the gate's verdicts instead of failing.
"""
import os
import pathlib
import re
import shutil
import subprocess
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import oracle  # noqa: E402

FATAL = ("terminate called", "what():", "Aborted", "AddressSanitizer", "runtime error:", "Segmentation")
GATE_TIMEOUT = 300


def run_gate(humanav, case):
    args = [humanav, "gate", "--constraints", case["path"], "--expect", case["expect"]]
    if case["scenario"]:
        args += ["--scenario", case["scenario"]]
    if case["horizon"] is not None:
        args += ["--horizon", str(case["horizon"])]
    try:
        run = subprocess.run(args, capture_output=True, text=True, timeout=GATE_TIMEOUT)
        return run.returncode, run.stdout, run.stderr
    except subprocess.TimeoutExpired:
        return None, "", f"gate did not end within {GATE_TIMEOUT} s"
    except OSError as error:
        return None, "", f"gate could not be run: {error}"


def gate_summary(stdout):
    """The meaning stage's line and the verdict line below it, for tables and messages."""
    lines = stdout.splitlines()
    for i, line in enumerate(lines):
        if line.strip().startswith("meaning"):
            rest = [l.strip() for l in lines[i + 1:i + 2] if l.startswith(" " * 8)]
            return " ".join([re.sub(r"\s+", " ", line.strip())] + rest)
    return lines[0].strip() if lines else ""


def check(case, result, gate):
    """Why the gate's answer disagrees with what the case requires, or None."""
    rc, out, err = gate
    text = out + err
    if rc is None:
        return err
    if rc < 0:
        return f"the gate was killed by signal {-rc}"
    if any(f in text for f in FATAL):
        return "the gate printed crash text"
    if result["verdict"] == "error":
        return f"the oracle could not judge the case: {result['error']}"
    if case["intended"] and case["intended"] != result["verdict"]:
        return f"the case was written to be {case['intended']}, the oracle calls it {result['verdict']} (oracle or case wrong)"
    mode = case["gate"]
    if mode == "refused":
        if rc != 1:
            return f"the case must be refused (exit 1), the gate exited {rc}"
        base = re.escape(os.path.basename(case["path"]))
        for line in case["refused_lines"]:
            located = re.compile(rf"(?:^|/){base}:{line}:\d+(?:-\d+)?: error: .*\[[a-z0-9-]+\]", re.M)
            if not located.search(text):
                return f"no error with a diagnostic id located at line {line} (the statement outside the fragment)"
        return None
    if mode == "fails":
        located = re.search(rf"(?:^|/){re.escape(os.path.basename(case['path']))}:\d+:\d+(?:-\d+)?: error: ", text, re.M)
        if rc != 1:
            return f"the case is broken beyond the oracle's reach: the gate must fail (exit 1), it exited {rc}"
        if not re.search(r"^\s*meaning\s+FAILED", out, re.M) and not located:
            return "the gate failed, but neither in its meaning stage nor with an error located in the case"
        return None
    if mode == "needs-report":
        # Correct where the report is there, but the constraints demand the report itself (a landmark at
        # a junction): without it no plan is left, and the lint stage, which judges the report-free
        # world, says so. The meaning stage must pass.
        if rc != 1 or "[contradiction]" not in text:
            return f"the constraints need a report: lint must report [contradiction] and the gate exit 1 (it exited {rc})"
        if not re.search(r"^\s*meaning\s+passed", out, re.M):
            return "the meaning stage must pass (the oracle calls the case correct)"
        return None
    if mode == "not-proven":
        if rc != 1:
            return f"the verifier cannot bound this case: the gate must fail (exit 1), it exited {rc}"
        if result["verdict"] == "correct" and "not proven" not in text.lower():
            return "the gate failed without saying \"not proven\""
        return None
    if result["verdict"] == "broken":
        if rc != 1:
            return f"the oracle found a breaking plan; the gate must fail (exit 1), it exited {rc}"
        if not re.search(r"^\s*parse\s+passed", out, re.M):
            return "the gate failed, but not after a passed parse stage (the case itself is unreadable?)"
        base = re.escape(os.path.basename(case["path"]))
        located = re.search(rf"(?:^|/){base}:\d+:\d+(?:-\d+)?: error: ", text, re.M)
        if not re.search(r"^\s*meaning\s+FAILED", out, re.M) and not located:
            return "the gate failed, but neither in its meaning stage nor with an error located in the case"
        return None
    if rc != 0:
        return f"the oracle calls the case correct; the gate must pass (exit 0), it exited {rc}"
    return None


def judge_and_gate(path):
    case, result = oracle._judge_path(path)
    return case, result, run_gate(oracle._solver.humanav, case)


def main(argv):
    args = list(argv)
    jobs, table = 2, False
    if "--jobs" in args:
        i = args.index("--jobs")
        jobs = int(args[i + 1])
        del args[i:i + 2]
    if "--table" in args:
        args.remove("--table")
        table = True
    if len(args) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    humanav, clingo = args[0], args[1]
    if not (os.path.isfile(clingo) and os.access(clingo, os.X_OK)) and not shutil.which(clingo):
        print(f"skipped: no clingo binary ({clingo}); the oracle needs it")
        return 77
    paths = args[2:] or oracle.case_files()
    started = time.monotonic()
    paths = sorted(paths, key=lambda p: (oracle.read_case(p)["expect"], str(p)))
    if jobs <= 1:
        oracle._init(humanav, clingo)
        results = [judge_and_gate(p) for p in paths]
    else:
        with oracle.Pool(jobs, initializer=oracle._init, initargs=(humanav, clingo)) as pool:
            results = pool.map(judge_and_gate, paths, chunksize=1)
    results.sort(key=lambda r: r[0]["name"])
    passed = failed = 0
    rows = []
    for case, result, gate in results:
        why = check(case, result, gate)
        rc, out, err = gate
        verdict = oracle.describe_witness(result) if result["verdict"] == "broken" else result["verdict"]
        if result["verdict"] == "error":
            verdict = f"error: {result['error']}"
        rows.append((case, result, gate, why))
        if why is None:
            passed += 1
            if not table:
                print(f"ok   {case['name']} ({case['class']}, gate: {case['gate']}): oracle {result['verdict']}, gate exit {rc}")
            continue
        failed += 1
        if table:
            continue
        print(f"FAIL {case['name']} ({case['class']}, gate: {case['gate']}, expect {case['expect']}"
              f"{', scenario ' + os.path.basename(case['scenario']) if case['scenario'] else ''}"
              f"{', horizon ' + str(case['horizon']) if case['horizon'] is not None else ''}): {why}")
        print(f"  oracle: {verdict}")
        print(f"  oracle looked at: {oracle.describe_looked(result)}")
        print(f"  gate exit {rc}: {gate_summary(out)}")
        errors = [l for l in (out + err).splitlines() if ": error: " in l][:3]
        for line in errors:
            print(f"  gate: {line}")
    if table:
        print("| case | class | gate header | oracle | gate exit | gate meaning stage | agrees |")
        print("|---|---|---|---|---|---|---|")
        for case, result, gate, why in rows:
            verdict = result["verdict"]
            if verdict == "broken":
                verdict = f"broken: {result['kind']} at n={result['n']}, {result['scenario']}"
            meaning = gate_summary(gate[1]).replace("|", "\\|")
            errs = [l.split(": error: ", 1)[1] for l in (gate[1] + gate[2]).splitlines() if ": error: " in l][:1]
            if errs:
                meaning = (meaning + "; error: " + errs[0]).replace("|", "\\|")
            print(f"| {case['name']} | {case['class']} | {case['gate']} | {verdict} | {gate[0]} | {meaning} | "
                  f"{'yes' if why is None else 'NO: ' + why} |")
    print(f"suite time: {time.monotonic() - started:.0f} s (wall, {jobs} jobs)", file=sys.stderr)
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
