#!/usr/bin/env python3
"""Statement fast path benchmark (docs/PERFORMANCE.md, issue 16 item 4). Measures, never asserts.

Two builds of humanav on the paper's ID1 constraints, with bare clingo on the program humanav
emits as the peer: instruction counts (callgrind, every process summed: verify and plan run in a
supervised child) and wall time, paired and interleaved (run i of every command back to back,
the order rotating; ratios are medians of the per-pair ratios, planner_bench.interleaved).

  check ID1.dl --passes none      (the frontend alone)
  verify --constraints ID1.dl --expect left,straight,right      peer: clingo 0 -q on the H=3 program
  plan --constraints ID1.dl --horizon 10                        peer: clingo 1000 -q on its program

Usage: bench/fast_path_bench.py --base OLD_HUMANAV [--humanav build/humanav] [--runs 20]
Prints Markdown on standard output.
"""
import argparse
import os
import subprocess
import sys
import tempfile

from planner_bench import CLINGO, PAPER, ROOT, interleaved, load

ID1 = os.path.join(PAPER, "ID1.dl")


def instructions(argv):
    """Instructions of the whole command, summed over the processes callgrind followed."""
    proc = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null"] + argv,
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    counts = [int(line.split()[-1]) for line in proc.stderr.splitlines() if "Collected" in line]
    if not counts:
        sys.exit(f"callgrind counted nothing for {argv}")
    return sum(counts)


def mega(n):
    return f"{n / 1e6:.1f} M"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--base", required=True, help="humanav built before the change")
    parser.add_argument("--humanav", default=os.path.join(ROOT, "build", "humanav"))
    parser.add_argument("--runs", type=int, default=20)
    args = parser.parse_args()
    base, new = os.path.abspath(args.base), os.path.abspath(args.humanav)

    with tempfile.TemporaryDirectory() as tmp:
        programs = {}
        for horizon in (3, 10):
            path = os.path.join(tmp, f"id1-{horizon}.lp")
            with open(path, "w") as out:
                subprocess.run([new, "plan", "--constraints", ID1, "--horizon", str(horizon), "--emit-program"],
                               stdout=out, stderr=subprocess.DEVNULL, check=True)
            programs[horizon] = path
        cases = [
            ("`check ID1.dl --passes none`", ["check", ID1, "--passes", "none"], None),
            ("`verify --constraints ID1.dl --expect left,straight,right`",
             ["verify", "--constraints", ID1, "--expect", "left,straight,right"], [CLINGO, "0", "-q", programs[3]]),
            ("`plan --constraints ID1.dl --horizon 10`", ["plan", "--constraints", ID1, "--horizon", "10"],
             [CLINGO, "1000", "-q", programs[10]]),
        ]
        print(f"Instructions (callgrind, all processes), load average {load()}:\n")
        print("| command | before | after | after / before | peer | before / peer | after / peer |")
        print("|---|---|---|---|---|---|---|")
        for name, argv, peer in cases:
            b, a = instructions([base] + argv), instructions([new] + argv)
            row = f"| {name} | {mega(b)} | {mega(a)} | {a / b:.2f}x |"
            if peer:
                p = instructions(peer)
                row += f" `clingo {' '.join(peer[1:-1])}`: {mega(p)} | {b / p:.2f}x | {a / p:.2f}x |"
            else:
                row += " — | — | — |"
            print(row)
        print(f"\nWall time, paired and interleaved, {args.runs} runs each (after / before: median of the")
        print("per-pair ratios; after / peer: ratio of the medians):\n")
        print("| command | before | after | after / before | peer | after / peer | load |")
        print("|---|---|---|---|---|---|---|")
        for name, argv, peer in cases:
            commands = {"before": [base] + argv, "after": [new] + argv}
            if peer:
                commands["peer"] = peer
            medians, ratios, median_load = interleaved(commands, args.runs)
            row = f"| {name} | {medians['before'] * 1e3:.1f} ms | {medians['after'] * 1e3:.1f} ms | {ratios['after']:.2f}x |"
            if peer:
                row += f" {medians['peer'] * 1e3:.1f} ms | {medians['after'] / medians['peer']:.2f}x |"
            else:
                row += " — | — |"
            print(row + f" {median_load:.1f} |")


if __name__ == "__main__":
    main()
