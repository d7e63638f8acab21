#!/usr/bin/env python3
"""The symbolic verifier against the enumerating one (docs/PERFORMANCE.md, issue 15). Measures, never asserts.

Paired and interleaved as bench/planner_bench.py (its helpers): run i of every command back to back,
the order rotating; ratios are medians of the per-pair ratios; the load average is printed.

  1. verify ID1: the default scope (every route from 3 junctions on, every sensor report), the same
     narrowed to exactly 3 junctions (--horizon 3), the former enumerating check (--enumerate) and
     `clingo 0` on the single-horizon program (`plan --emit-program --horizon 3`); gate on ID1.
  2. N junctions of unknown kind ("straight N-1 times, then left", positional constraints) for
     N = 4, 8, 12, 14, 16, 20, 30: the symbolic verify (default scope) against --enumerate (2^N plans;
     skipped once one run takes longer than --enumerate-limit seconds), with an SVG plot.

Usage: bench/verify_symbolic.py [--humanav build/humanav] [--runs 10] [--svg docs/verify-scaling.svg]
Prints Markdown on standard output.
"""
import argparse
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from planner_bench import CLINGO, PAPER, ROOT, interleaved, load, svg_plot, wall  # noqa: E402


def positional(directory, n):
    path = os.path.join(directory, f"straight-{n}.lp")
    with open(path, "w") as out:
        for t in range(1, n):
            out.write(f":- not cross_straight({t}).\n")
        out.write(f":- not cross_left({n}).\n")
    return path, ",".join(["straight"] * (n - 1) + ["left"])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--humanav", default=os.path.join(ROOT, "build", "humanav"))
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--enumerate-limit", type=float, default=20.0)
    parser.add_argument("--svg", default=os.path.join(ROOT, "docs", "verify-scaling.svg"))
    args = parser.parse_args()
    h = args.humanav
    id1 = os.path.join(PAPER, "ID1.dl")
    expect = "left,straight,right"
    with tempfile.TemporaryDirectory() as tmp:
        program = os.path.join(tmp, "id1.lp")
        with open(program, "w") as out:
            out.write(subprocess.run([h, "plan", "--constraints", id1, "--horizon", "3", "--emit-program"],
                                     stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True).stdout)
        commands = {
            "verify (every route, every report)": [h, "verify", "--constraints", id1, "--expect", expect],
            "verify --horizon 3": [h, "verify", "--constraints", id1, "--expect", expect, "--horizon", "3"],
            "verify --enumerate (former check)": [h, "verify", "--constraints", id1, "--expect", expect, "--enumerate"],
            "clingo 0 (single horizon)": [CLINGO, "0", "-q", program],
            "gate (every route, every report)": [h, "gate", "--constraints", id1, "--expect", expect],
        }
        medians, ratios, avg = interleaved(commands, args.runs)
        print(f"### verify ID1 ({args.runs} paired runs, load {avg:.1f})\n")
        print("| command | median wall | ratio to the default verify |")
        print("|---|--:|--:|")
        for name in commands:
            print(f"| {name} | {medians[name] * 1000:.1f} ms | {ratios[name]:.2f} |")
        base = "verify --enumerate (former check)"
        print(f"\nthe default verify is {1 / ratios[base]:.2f}x the former check, "
              f"{1 / ratios['clingo 0 (single horizon)']:.2f}x bare clingo 0 (paired medians)\n")

        sizes = [4, 8, 12, 14, 16, 20, 30]
        symbolic, enumerated = [], []
        enumerate_alive = True
        print(f"### N junctions of unknown kind (median of {max(3, args.runs // 2)} runs, load {load()})\n")
        print("| N | symbolic verify | verify --enumerate | verdicts |")
        print("|--:|--:|--:|---|")
        for n in sizes:
            path, seq = positional(tmp, n)
            sym_cmd = [h, "verify", "--constraints", path, "--expect", seq]
            runs = max(3, args.runs // 2)
            times = sorted(wall(sym_cmd)[0] for _ in range(runs))
            sym = times[len(times) // 2]
            verdict_sym = subprocess.run(sym_cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                                         text=True).stdout.splitlines()[0]
            symbolic.append(sym * 1000)
            enum_text, verdict_enum = "skipped", ""
            if enumerate_alive:
                enum_cmd = [h, "verify", "--constraints", path, "--expect", seq, "--enumerate",
                            "--time-limit", str(int(args.enumerate_limit * 3))]
                seconds, proc = wall(enum_cmd)
                verdict_enum = proc.stdout.decode().splitlines()[0] if proc.stdout else f"exit {proc.returncode}"
                enumerated.append(seconds * 1000)
                enum_text = f"{seconds * 1000:.0f} ms"
                if seconds > args.enumerate_limit:
                    enumerate_alive = False
            else:
                enumerated.append(float("nan"))
            print(f"| {n} | {sym * 1000:.0f} ms | {enum_text} | {verdict_sym}; {verdict_enum} |")
        svg_plot(args.svg, sizes, [("symbolic verify", symbolic), ("verify --enumerate", enumerated)],
                 "verify: N junctions of unknown kind", "ms (whole process)")
        print(f"\nplot: {os.path.relpath(args.svg, ROOT)}")


if __name__ == "__main__":
    main()
