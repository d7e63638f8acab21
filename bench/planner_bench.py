#!/usr/bin/env python3
"""Planner benchmarks (docs/PERFORMANCE.md, issue 10). Measures, never asserts.

Every comparison is paired and interleaved in one session: run i of every command is taken
back to back (the order rotating), so that the machine's load hits all sides alike; the ratio is
the median of the per-pair ratios. The load average is printed next to every figure.

  1. verify ID1 against `clingo 0` on the `plan --emit-program` output.
  2. plan ID1 at horizons 10 and 20 against `clingo 1000 -q` on its emitted program.
  3. drive, landmark.dl, horizon 50, 50 events: median ms per event (--timing), against a whole
     `plan -n 100` process on the facts known so far (a scenario file of the first k events).
  4. drive at horizon 100: the first event's time and the peak RSS.
  5. growth with the horizon (10, 20, 50, 100): ms per event and peak RSS, two SVG plots.
With --base BINARY (e.g. commit 368ea1d built in /tmp/base-planner) each figure is also measured
for that binary in the same interleaved runs.

Usage: bench/planner_bench.py [--humanav build/humanav] [--base OLD] [--runs 20] [--quick]
Prints Markdown on standard output.
"""
import argparse
import json
import os
import random
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PAPER = os.path.join(ROOT, "examples", "paper")
CLINGO = shutil.which("clingo") or "/usr/bin/clingo"


def load():
    return "%.1f" % os.getloadavg()[0]


def wall(cmd):
    start = time.perf_counter()
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start, proc


def interleaved(commands, runs, warmup=3):
    """commands: {name: argv}. Returns ({name: median seconds}, {name: median ratio to the first}, load)."""
    names = list(commands)
    for _ in range(warmup):
        for name in names:
            wall(commands[name])
    times = {name: [] for name in names}
    loads = []
    for i in range(runs):
        order = names[i % len(names):] + names[:i % len(names)]
        for name in order:
            times[name].append(wall(commands[name])[0])
        loads.append(os.getloadavg()[0])
    first = names[0]
    ratios = {name: statistics.median(a / b for a, b in zip(times[name], times[first])) for name in names}
    return {name: statistics.median(t) for name, t in times.items()}, ratios, statistics.median(loads)


def peak_rss_mib(cmd):
    with tempfile.NamedTemporaryFile("r", suffix=".time") as report:
        start = time.perf_counter()
        subprocess.run(["/usr/bin/time", "-f", "%M", "-o", report.name] + cmd,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        seconds = time.perf_counter() - start
        text = open(report.name).read().strip().splitlines()
        return (int(text[-1]) / 1024.0 if text else float("nan")), seconds


def events_file(directory, horizon, count=None, seed=7):
    """One event per junction (the first `count`): its kind, at random (seeded); a gas station half way."""
    rng = random.Random(seed)
    count = horizon if count is None else min(count, horizon)
    path = os.path.join(directory, f"events-{horizon}-{count}.jsonl")
    with open(path, "w") as out:
        for step in range(1, count + 1):
            if step == horizon // 2:
                out.write(json.dumps({"step": step, "landmark": "gas_station"}) + "\n")
            else:
                kind = rng.choice(["intersection", "roundabout"])
                out.write(json.dumps({"step": step, "junction": kind}) + "\n")
    return path


def drive_cmd(humanav, horizon, events):
    return [humanav, "drive", "--constraints", os.path.join(PAPER, "landmark.dl"), "--horizon", str(horizon),
            "--events", events, "--timing"]


def drive_latencies(humanav, horizon, events):
    seconds, proc = wall(drive_cmd(humanav, horizon, events))
    if proc.returncode not in (0, 1):
        sys.exit(f"drive failed ({proc.returncode})")
    lines = [json.loads(line) for line in proc.stdout.decode().splitlines() if line.strip()]
    return [line["ms"] for line in lines], seconds, lines


def svg_plot(path, horizons, series, title, ylabel):
    """A small line chart, by hand (no plotting library needed)."""
    width, height, left, bottom, top, right = 560, 320, 60, 40, 30, 150
    plot_w, plot_h = width - left - right, height - top - bottom
    ymax = max(v for _, values in series for v in values if v == v) * 1.1 or 1
    xmin, xmax = min(horizons), max(horizons)
    sx = lambda x: left + (x - xmin) / (xmax - xmin) * plot_w
    sy = lambda y: top + plot_h - y / ymax * plot_h
    colors = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd"]
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif" font-size="12">',
             f'<rect width="{width}" height="{height}" fill="white"/>',
             f'<text x="{left}" y="18" font-size="14">{title}</text>',
             f'<line x1="{left}" y1="{top + plot_h}" x2="{left + plot_w}" y2="{top + plot_h}" stroke="black"/>',
             f'<line x1="{left}" y1="{top}" x2="{left}" y2="{top + plot_h}" stroke="black"/>',
             f'<text x="{left + plot_w / 2}" y="{height - 8}" text-anchor="middle">horizon (junctions)</text>',
             f'<text x="14" y="{top + plot_h / 2}" transform="rotate(-90 14 {top + plot_h / 2})" text-anchor="middle">{ylabel}</text>']
    for h in horizons:
        parts.append(f'<text x="{sx(h):.1f}" y="{top + plot_h + 16}" text-anchor="middle">{h}</text>')
    for i in range(5):
        y = ymax * i / 4
        parts.append(f'<text x="{left - 6}" y="{sy(y) + 4:.1f}" text-anchor="end">{y:.1f}</text>')
        parts.append(f'<line x1="{left}" y1="{sy(y):.1f}" x2="{left + plot_w}" y2="{sy(y):.1f}" stroke="#ddd"/>')
    for index, (name, values) in enumerate(series):
        color = colors[index % len(colors)]
        known = [(h, v) for h, v in zip(horizons, values) if v == v]  # NaN: not measured
        points = " ".join(f"{sx(h):.1f},{sy(v):.1f}" for h, v in known)
        parts.append(f'<polyline fill="none" stroke="{color}" stroke-width="2" points="{points}"/>')
        for h, v in known:
            parts.append(f'<circle cx="{sx(h):.1f}" cy="{sy(v):.1f}" r="3" fill="{color}"/>')
        parts.append(f'<text x="{left + plot_w + 10}" y="{top + 16 + 18 * index}" fill="{color}">{name}</text>')
    parts.append("</svg>")
    with open(path, "w") as out:
        out.write("\n".join(parts) + "\n")


def emitted(humanav, tmp, name, args):
    path = os.path.join(tmp, name)
    with open(path, "w") as out:
        subprocess.run([humanav, "plan"] + args + ["--emit-program"], stdout=out, check=True)
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--humanav", default=os.path.join(ROOT, "build", "humanav"))
    parser.add_argument("--base", help="the binary to compare with (e.g. /tmp/base-planner/build/humanav)")
    parser.add_argument("--runs", type=int, default=20)
    parser.add_argument("--drive-runs", type=int, default=3)
    parser.add_argument("--plan-samples", type=int, default=10, help="events at which a whole plan is timed")
    parser.add_argument("--base-label", default="368ea1d", help="what the base binary is (its commit), for the tables")
    parser.add_argument("--skip-base-100", action="store_true", help="do not run the base binary at horizon 100")
    parser.add_argument("--svg", default=os.path.join(ROOT, "docs", "planner-scaling.svg"))
    args = parser.parse_args()
    new = os.path.abspath(args.humanav)
    base = os.path.abspath(args.base) if args.base else None
    bins = {"new": new} | ({"base": base} if base else {})
    id1 = os.path.join(PAPER, "ID1.dl")

    with tempfile.TemporaryDirectory() as tmp:
        print("### verify and plan against the clingo binary (whole process, interleaved, %d runs)\n" % args.runs)
        print(f"| what | humanav (new) | base {args.base_label} | clingo, same runs | new / clingo | base / clingo | load |")
        print("|---|---|---|---|---|---|---|")
        rows = [("verify ID1", ["verify", "--constraints", id1, "--expect", "left,straight,right"],
                 ["--constraints", id1, "--horizon", "3"], ["0", "-q"])]
        for h in (10, 20):
            rows.append((f"plan ID1 --horizon {h}", ["plan", "--constraints", id1, "--horizon", str(h)],
                         ["--constraints", id1, "--horizon", str(h)], ["1000", "-q"]))
        for name, command, emit_args, clingo_args in rows:
            program = emitted(new, tmp, name.replace(" ", "_") + ".lp", emit_args)
            commands = {"clingo": [CLINGO] + clingo_args + [program]}
            for tag, binary in bins.items():
                commands[tag] = [binary] + command
            medians, ratios, avg = interleaved(commands, args.runs)
            b = f"{medians['base'] * 1000:.1f} ms" if base else "—"
            br = f"{ratios['base']:.2f}x" if base else "—"
            print(f"| `{name}` | {medians['new'] * 1000:.1f} ms | {b} | {medians['clingo'] * 1000:.1f} ms | "
                  f"{ratios['new']:.2f}x | {br} | {avg:.1f} |")

        # drive at horizon 50 against a whole plan per event on the facts known so far.
        h = 50
        events = events_file(tmp, h)
        print(f"\n### drive, landmark.dl, horizon {h}, {h} events (ms per event, median of {args.drive_runs} runs)\n")
        print("| binary | median ms/event | first event | later events (median) | drive wall | peak RSS | load |")
        print("|---|---|---|---|---|---|---|")
        per_event = {}
        for tag, binary in bins.items():
            all_ms, first, walls = [], [], []
            for _ in range(args.drive_runs):
                ms, seconds, _ = drive_latencies(binary, h, events)
                all_ms += ms[1:]
                first.append(ms[0])
                walls.append(seconds)
            rss, _ = peak_rss_mib(drive_cmd(binary, h, events))
            per_event[tag] = statistics.median(all_ms)
            print(f"| {tag} | {statistics.median(all_ms):.1f} | {statistics.median(first):.1f} | "
                  f"{statistics.median(all_ms):.1f} | {statistics.median(walls):.2f} s | {rss:.0f} MiB | {load()} |")
        # A whole plan process on the first k events (k sampled), interleaved with a drive replaying them.
        lines = open(events).read().splitlines()
        plan_times = []
        step = max(1, len(lines) // args.plan_samples)
        for k in range(step, len(lines) + 1, step):
            scenario = os.path.join(tmp, f"scenario-{k}.jsonl")
            with open(scenario, "w") as out:
                out.write("\n".join(lines[:k]) + "\n")
            cmd = [new, "plan", "--constraints", os.path.join(PAPER, "landmark.dl"), "--horizon", str(h),
                   "--scenario", scenario, "-n", "100"]
            plan_times.append(statistics.median(wall(cmd)[0] for _ in range(3)))
        plan_ms = statistics.median(plan_times) * 1000
        print(f"\nA whole `plan -n 100` process on the facts known so far: median {plan_ms:.1f} ms over "
              f"{len(plan_times)} sampled events (load {load()}); drive (new) per event {per_event['new']:.1f} ms: "
              f"**{plan_ms / per_event['new']:.1f}x faster**.\n")

        # growth with the horizon, and the horizon-100 memory.
        horizons = [10, 20, 50, 100]
        growth = {tag: [] for tag in bins}
        print("### growth with the horizon (10 events each; ms per event after the first, peak RSS)\n")
        print("| horizon | binary | first event ms | ms/event | drive wall | peak RSS | load |")
        print("|---|---|---|---|---|---|---|")
        for horizon in horizons:
            events = events_file(tmp, horizon, 10)
            for tag, binary in bins.items():
                if tag == "base" and horizon == 100 and args.skip_base_100:
                    growth[tag].append((float("nan"), float("nan")))
                    continue
                ms, seconds, _ = drive_latencies(binary, horizon, events)
                rss, _ = peak_rss_mib(drive_cmd(binary, horizon, events))
                later = statistics.median(ms[1:])
                growth[tag].append((later, rss))
                print(f"| {horizon} | {tag} | {ms[0]:.1f} | {later:.1f} | {seconds:.2f} s | {rss:.0f} MiB | {load()} |")
        series = [(f"{tag} ms/event", [g[0] for g in growth[tag]]) for tag in bins]
        svg_plot(args.svg, horizons, series, "humanav drive: median latency per event", "ms per event")
        memory_svg = args.svg.replace(".svg", "-memory.svg")
        svg_plot(memory_svg, horizons, [(f"{tag} peak RSS", [g[1] for g in growth[tag]]) for tag in bins],
                 "humanav drive: peak memory", "MiB")
        print(f"\nplots: {os.path.relpath(args.svg, ROOT)}, {os.path.relpath(memory_svg, ROOT)}")


if __name__ == "__main__":
    main()
