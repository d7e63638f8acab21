"""What the seed-driven fuzzers (roundtrip_fuzz.py, safety_fuzz.py) share: their common flags, the
check that both binaries exist, running one check per seed on a thread pool, and counting outcomes.

A fuzzer's check takes a seed and returns a result whose status says what happened; the pool only
runs the checks (each one starts humanav and clingo processes, so threads suffice).
"""
import argparse
import os
import shutil
import subprocess
from concurrent.futures import ThreadPoolExecutor

SKIP = 77  # ctest's SKIP_RETURN_CODE for these tests


def parser(doc):
    """An argument parser with the flags every fuzzer takes."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--humanav", required=True)
    ap.add_argument("--clingo", default="/usr/bin/clingo")
    ap.add_argument("--seeds", default="0:300", help="FIRST:COUNT")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=20)
    return ap


def missing_tools(args):
    """A skip message when humanav or the clingo binary is absent, else None."""
    if os.access(args.humanav, os.X_OK) and shutil.which(args.clingo):
        return None
    return f"SKIP: needs {args.humanav} and the clingo binary ({args.clingo})"


def seed_range(args):
    """The seeds of --seeds FIRST:COUNT, as (first, last, range)."""
    first, count = (int(x) for x in args.seeds.split(":"))
    return first, first + count - 1, range(first, first + count)


def run_seeds(check, args):
    """check(seed) for every seed of --seeds, --jobs at a time, results in seed order."""
    _, _, seeds = seed_range(args)
    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        return list(pool.map(check, seeds))


def run(cmd, timeout):
    """(exit status, stdout, stderr) of cmd; the status is None when it ran out of time."""
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        return p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired:
        return None, "", "timeout"


def summary(title, args, statuses):
    """'TITLE, seeds A..B: ok 290, skipped 10' from the statuses of the results."""
    first, last, _ = seed_range(args)
    counts = {}
    for status in statuses:
        counts[status] = counts.get(status, 0) + 1
    return f"{title}, seeds {first}..{last}: " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items()))
