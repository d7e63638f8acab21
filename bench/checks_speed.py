#!/usr/bin/env python3
"""Issue 16, item 2: every check against `check --passes none` (parse only), before and after.

For each input (the 1 000 000-fact file of bench/gen_facts.sh and the 20 000-rule file of
bench/gen_rules.sh) runs four commands in rotation, run by run (base check, base none, new check,
new none, then the next round starts one further along), so that load changes hit all four alike:

    BASE check FILE        BASE check --passes none FILE
    NEW  check FILE        NEW  check --passes none FILE

and reports per command the median wall time and the median CPU time (user + system of the child),
and per binary the ratio check / none of the medians and the median of the per-round ratios.
With --instructions it also counts instructions with callgrind (repeatable on a loaded machine).
Target (issue 16): check <= 1.3x --passes none on both files.

Usage: bench/checks_speed.py --base OLD/humanav [--new build/humanav] [--runs N] [--instructions]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import time
from pathlib import Path

root = Path(__file__).resolve().parent.parent


def timed(command):
    before = os.times()
    start = time.perf_counter()
    subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.perf_counter() - start
    after = os.times()
    cpu = (after.children_user - before.children_user) + (after.children_system - before.children_system)
    return wall, cpu


def instructions(command):
    log = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null"] + command,
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True).stderr
    return sum(int(m.replace(",", "")) for m in re.findall(r"Collected : ([\d,]+)", log))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--base", required=True, help="humanav built before the change")
    parser.add_argument("--new", default=str(root / "build" / "humanav"))
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--instructions", action="store_true", help="also count instructions (callgrind)")
    args = parser.parse_args()
    facts = subprocess.run([str(root / "bench" / "gen_facts.sh"), "1000000"], capture_output=True, text=True,
                           check=True).stdout.strip()
    rules = subprocess.run([str(root / "bench" / "gen_rules.sh"), "20000"], capture_output=True, text=True,
                           check=True).stdout.strip()
    load = os.getloadavg()[0]
    print(f"load average at start: {load:.1f}; {args.runs} rounds; base {args.base}; new {args.new}")
    print()
    print("| input | command | base: median wall | base: median CPU | new: median wall | new: median CPU |")
    print("|---|---|---|---|---|---|")
    summary = []
    for name, path in (("facts_1000000.lp", facts), ("rules_20000.lp", rules)):
        commands = {
            ("base", "check"): [args.base, "check", path],
            ("base", "none"): [args.base, "check", "--passes", "none", path],
            ("new", "check"): [args.new, "check", path],
            ("new", "none"): [args.new, "check", "--passes", "none", path],
        }
        keys = list(commands)
        for key in keys:
            timed(commands[key])  # warm-up: page cache
        walls = {k: [] for k in keys}
        cpus = {k: [] for k in keys}
        for round_ in range(args.runs):
            for i in range(len(keys)):
                key = keys[(round_ + i) % len(keys)]
                wall, cpu = timed(commands[key])
                walls[key].append(wall)
                cpus[key].append(cpu)
        med = lambda xs: statistics.median(xs)
        for what in ("check", "none"):
            label = "`check`" if what == "check" else "`check --passes none`"
            print(f"| {name} | {label} | {med(walls[('base', what)]):.3f} s | {med(cpus[('base', what)]):.3f} s "
                  f"| {med(walls[('new', what)]):.3f} s | {med(cpus[('new', what)]):.3f} s |")
        for side in ("base", "new"):
            wall_ratio = med(walls[(side, "check")]) / med(walls[(side, "none")])
            cpu_ratio = med(cpus[(side, "check")]) / med(cpus[(side, "none")])
            paired = med([c / n for c, n in zip(cpus[(side, "check")], cpus[(side, "none")])])
            row = [name, side, wall_ratio, cpu_ratio, paired]
            if args.instructions:
                row += [instructions(commands[(side, "check")]), instructions(commands[(side, "none")])]
            summary.append(row)
    print()
    header = "| input | binary | check / none, wall | check / none, CPU | median of per-round CPU ratios |"
    rule = "|---|---|---|---|---|"
    if args.instructions:
        header += " instructions check | instructions none | check / none, instructions |"
        rule += "---|---|---|"
    print(header)
    print(rule)
    for row in summary:
        line = f"| {row[0]} | {row[1]} | {row[2]:.2f}x | {row[3]:.2f}x | {row[4]:.2f}x |"
        if args.instructions:
            line += f" {row[5] / 1e6:,.1f} M | {row[6] / 1e6:,.1f} M | {row[5] / row[6]:.2f}x |"
        print(line)
    print(f"\nload average at end: {os.getloadavg()[0]:.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
