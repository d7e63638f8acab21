#!/usr/bin/env python3
"""Issue 9 benchmark: the cost of the checks, whole process, paired and interleaved.

  reply   every check with --kb builtin on bench/checks/reply100.md (a 100-line LLM-style reply)
          against `check --passes none` (parse only) on the same file. Target: under 15 ms median.
  facts   every static check (statement-local and program-level, no --kb) on the 1 000 000-fact
          file of bench/gen_facts.sh against `check --passes none` on it. Target: at most 1.5x, and
          peak memory under `clingo --mode=gringo --text`'s on the same file.

Runs alternate (A, B, A, B, ...) so that a change in machine load hits both sides alike; medians
of wall time. Peak RSS: median of 3 runs under GNU time.
Usage: bench/checks.py [--runs N] [--facts-runs N] [--humanav PATH]
"""
import argparse
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

root = Path(__file__).resolve().parent.parent


def wall(command):
    start = time.perf_counter()
    subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def interleaved(a, b, runs):
    wall(a), wall(b)  # warm-up (page cache)
    ta, tb = [], []
    for _ in range(runs):
        ta.append(wall(a))
        tb.append(wall(b))
    return statistics.median(ta), statistics.median(tb)


def peak_rss_mib(command):
    samples = []
    for _ in range(3):
        proc = subprocess.run(["/usr/bin/time", "-v", *command], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                              text=True)
        for line in proc.stderr.splitlines():
            if "Maximum resident set size" in line:
                samples.append(int(line.split(":")[1]) / 1024)
    return statistics.median(samples)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--humanav", default=os.environ.get("HUMANAV", str(root / "build" / "humanav")))
    parser.add_argument("--runs", type=int, default=40)
    parser.add_argument("--facts-runs", type=int, default=5)
    parser.add_argument("--skip-facts", action="store_true")
    args = parser.parse_args()
    h = args.humanav
    load = os.getloadavg()
    print(f"machine: {os.cpu_count()} cores, load average {load[0]:.1f} {load[1]:.1f} {load[2]:.1f} at start")

    reply = str(root / "bench" / "checks" / "reply100.md")
    checks, none = interleaved([h, "check", "--kb", "builtin", reply], [h, "check", "--passes", "none", reply], args.runs)
    print("\n| 100-line reply, whole process | median wall time |")
    print("|---|---|")
    print(f"| `check --kb builtin` (all checks) | {checks * 1e3:.1f} ms |")
    print(f"| `check --passes none` (parse only) | {none * 1e3:.1f} ms |")
    print(f"| the checks' share | {(checks - none) * 1e3:.1f} ms ({checks / none:.2f}x) |")
    print(f"\n{args.runs} interleaved pairs after one warm-up.")

    if args.skip_facts:
        return 0
    facts = subprocess.run([str(root / "bench" / "gen_facts.sh"), "1000000"], capture_output=True, text=True,
                           check=True).stdout.strip()
    checks, none = interleaved([h, "check", facts], [h, "check", "--passes", "none", facts], args.facts_runs)
    rss_checks = peak_rss_mib([h, "check", facts])
    rss_none = peak_rss_mib([h, "check", "--passes", "none", facts])
    rss_gringo = peak_rss_mib(["clingo", "--mode=gringo", "--text", facts])
    print("\n| 1 000 000 facts, whole process | median wall time | peak RSS |")
    print("|---|---|---|")
    print(f"| `check` (all static checks) | {checks:.2f} s | {rss_checks:.1f} MiB |")
    print(f"| `check --passes none` (parse only) | {none:.2f} s | {rss_none:.1f} MiB |")
    print(f"| `clingo --mode=gringo --text` | | {rss_gringo:.1f} MiB |")
    print(f"| ratio (target <= 1.5x; memory under gringo) | {checks / none:.2f}x | {rss_checks / rss_gringo:.2f}x gringo |")
    print(f"\n{args.facts_runs} interleaved pairs after one warm-up.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
