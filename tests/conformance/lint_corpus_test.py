#!/usr/bin/env python3
"""No false alarms: `humanav check` reports no error on a program that its own tool accepts.

  clingo examples  every unit of /usr/share/doc/gringo/examples (the units of
                   tests/conformance/roundtrip_cases.txt, every other .lp file on its own) that
                   `clingo --mode=gringo` grounds without error must give no error from
                   `humanav check --allow-scripts` (scripts are the examples' own, trusted).
  DLV2 corpus      every NAME.asp of ../shared/corpora/dlv2-parser that DLV2 printed back
                   (NAME.printed exists) must give no error from `humanav check --from dlv2`
                   other than one refusing a construct by name (as conformance.dlv2_corpus).

Errors that refuse a construct humanav does not support (theory atoms, ...) are not false alarms,
nor is a [contradiction] on a program that the clingo binary, solving it, proves to have no answer
set (the DLV2 corpus holds such programs on purpose: `a. :- a.`); those are counted as confirmed.
Prints the warnings per id on each corpus (for docs/diagnostics/README.md; `--list ID` prints every
location of one id, for review). Exits 1 on a false alarm, 77 (ctest skip) when neither corpus is
present.
"""
import argparse
import collections
import concurrent.futures
import json
import subprocess
import sys
import tempfile
from pathlib import Path

SKIP = 77
REFUSALS = {"unsupported-construct", "theory-unsupported", "limit-exceeded", "include-refused", "dialect-feature",
            "not-expressible"}


def clingo_accepts(clingo, files, extra, timeout):
    # Some examples' scripts write files into the working directory: give them a scratch one.
    try:
        with tempfile.TemporaryDirectory() as scratch:
            proc = subprocess.run([clingo, "--mode=gringo", "--text", *extra, *[str(Path(f).resolve()) for f in files]],
                                  capture_output=True, timeout=timeout, cwd=scratch)
    except subprocess.TimeoutExpired:
        return True  # grounding took long but did not fail: accepted
    return proc.returncode in (0, 10, 20, 30) and b"error" not in proc.stderr


def clingo_unsatisfiable(clingo, files, extra, timeout):
    """The oracle for [contradiction]: clingo's exit code 20 is UNSATISFIABLE, proven."""
    try:
        with tempfile.TemporaryDirectory() as scratch:
            proc = subprocess.run([clingo, "1", "--quiet=2", *extra, *[str(Path(f).resolve()) for f in files]],
                                  capture_output=True, timeout=timeout, cwd=scratch)
    except subprocess.TimeoutExpired:
        return False
    return proc.returncode == 20


def humanav_check(humanav, files, args, timeout):
    command = [humanav, "check", "--format", "json", "--max-diagnostics", "0", *args, *map(str, files)]  # every warning counted
    try:
        proc = subprocess.run(command, capture_output=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, f"no answer within {timeout} s"
    try:
        doc = json.loads(proc.stdout.decode("utf-8", "replace"))
    except json.JSONDecodeError:
        return None, f"exit {proc.returncode}, not JSON: {proc.stderr.decode('utf-8', 'replace')[:200]}"
    return doc["diagnostics"], None


def clingo_units(examples, cases_file):
    units, named = [], set()
    for line in cases_file.read_text().splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        files, _, extra = line.partition(" -- ")
        paths = [examples / f for f in files.split()]
        units.append((paths, extra.split()))
        named.update(paths)
    for path in sorted(examples.rglob("*.lp")):
        if path not in named:
            units.append(([path], []))
    return units


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--humanav", required=True)
    parser.add_argument("--clingo", default="/usr/bin/clingo")
    parser.add_argument("--examples", default="/usr/share/doc/gringo/examples")
    parser.add_argument("--cases", required=True)
    parser.add_argument("--corpus", required=True)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--timeout", type=float, default=30)
    parser.add_argument("--list", action="append", default=[], help="print every location of this id")
    args = parser.parse_args()

    examples, corpus = Path(args.examples), Path(args.corpus)
    jobs = []  # (corpus name, files, humanav args, clingo extra args, the files clingo reads)
    if not Path(args.clingo).exists():
        print(f"skipped: {args.clingo} (the oracle) is absent")
        return SKIP
    if examples.is_dir():
        for files, extra in clingo_units(examples, Path(args.cases)):
            jobs.append(("clingo examples", files, ["--allow-scripts", "--include-path", str(files[0].parent)], extra,
                         files))
    else:
        print(f"skipping the clingo examples: {examples} is absent")
    if corpus.is_dir():
        for asp in sorted(corpus.glob("*.asp")):
            printed = Path(str(asp)[: -len(".asp")] + ".printed")
            if printed.exists():
                jobs.append(("DLV2 corpus", [asp], ["--from", "dlv2"], [], [printed]))
    else:
        print(f"skipping the DLV2 corpus: {corpus} is absent")
    if not jobs:
        return SKIP

    def run(job):
        name, files, hargs, extra, oracle_files = job
        if not clingo_accepts(args.clingo, oracle_files, extra, args.timeout):
            return name, files, None, "clingo rejects it", False
        diagnostics, problem = humanav_check(args.humanav, files, hargs, args.timeout)
        unsat = bool(diagnostics) and any(d["id"] == "contradiction" and d["severity"] == "error" for d in diagnostics) \
            and clingo_unsatisfiable(args.clingo, oracle_files, extra, args.timeout)
        return name, files, diagnostics, problem, unsat

    warnings = collections.defaultdict(collections.Counter)
    checked = collections.Counter()
    false_alarms, listed = [], []
    confirmed = collections.Counter()
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for name, files, diagnostics, problem, unsat in pool.map(run, jobs):
            if problem == "clingo rejects it":
                continue
            checked[name] += 1
            if problem:
                false_alarms.append(f"{' '.join(map(str, files))}: {problem}")
                continue
            for d in diagnostics:
                where = f"{d.get('file')}:{d.get('line')}:{d.get('column')}"
                if d["id"] in args.list:
                    listed.append(f"{d['severity']}: {where}: {d['message']} [{d['id']}]")
                if d["severity"] == "error" and d["id"] == "contradiction" and unsat:
                    confirmed[name] += 1
                elif d["severity"] == "error" and d["id"] not in REFUSALS:
                    false_alarms.append(f"{where}: {d['message']} [{d['id']}]")
                elif d["severity"] == "warning":
                    warnings[name][d["id"]] += 1
    for name in checked:
        counts = ", ".join(f"{i}: {n}" for i, n in sorted(warnings[name].items())) or "none"
        print(f"{name}: {checked[name]} programs checked; warnings per id: {counts}; "
              f"contradictions confirmed by clingo (no answer set): {confirmed[name]}")
    for line in listed:
        print(line)
    if false_alarms:
        print(f"{len(false_alarms)} false alarm(s): errors on programs their tool accepts")
        for line in false_alarms:
            print("  " + line)
        return 1
    print("no false alarms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
