#!/usr/bin/env python3
"""Safety like clingo: generated rules whose only binding of X is an arithmetic term, checked by
`humanav check` ([unsafe-variable]) and by the clingo binary ("'X' is unsafe"); both must agree,
rule by rule: no false alarm, no missed unsafety.

  safety_fuzz.py --humanav build/humanav --clingo /usr/bin/clingo --seeds 0:300

Exit status: 0 all agree, 1 a disagreement, 77 when clingo or humanav is missing.
"""
import argparse
import json
import os
import random
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor


def term(r, depth=0):
    """A term over the variables X (to be bound) and Y (bound by q(Y))."""
    k = r.randint(0, 10 if depth < 3 else 3)
    if k <= 1:
        return "X"
    if k == 2:
        return str(r.choice([0, 1, 2, 3, -1]))
    if k == 3:
        return r.choice(["Y", "a", "X"])
    if k == 4:
        return "-" + term(r, depth + 1)
    if k == 5:
        return "|" + term(r, depth + 1) + "|"
    if k == 6:
        return "f(" + term(r, depth + 1) + ")"
    op = r.choice(["+", "-", "*", "*", "/", "\\", "**"])
    return "(" + term(r, depth + 1) + op + term(r, depth + 1) + ")"


def rule(seed):
    r = random.Random(seed)
    t = term(r)
    if "X" not in t:
        t = "(X*" + t + ")" if r.random() < 0.5 else "(" + t + "+X)"
    form = r.randint(0, 2)
    if form == 0:
        return f"q(4). q(f(2)). r(X) :- q(Y), Y = {t}."
    if form == 1:
        return f"q(4). q(f(2)). r(X) :- q(Y), {t} = Y."
    return f"q(4). q(f(2)). r(X) :- q({t})."


def unsafe_by_clingo(clingo, path, timeout):
    p = subprocess.run([clingo, "--mode=gringo", "--text", path], capture_output=True, text=True, timeout=timeout)
    if p.returncode != 0 and "unsafe" not in p.stderr:
        return None  # another error: nothing to compare
    return "'X' is unsafe" in p.stderr


def unsafe_by_humanav(humanav, path, timeout):
    p = subprocess.run([humanav, "check", "--diagnostics-format", "json", path], capture_output=True, text=True,
                       timeout=timeout)
    if p.returncode >= 2:
        return None
    return "unsafe-variable" in p.stdout + p.stderr


def check(seed, args, work):
    text = rule(seed)
    path = os.path.join(work, f"{seed}.lp")
    with open(path, "w") as f:
        f.write(text + "\n")
    try:
        theirs = unsafe_by_clingo(args.clingo, path, args.timeout)
        ours = unsafe_by_humanav(args.humanav, path, args.timeout)
    except subprocess.TimeoutExpired:
        return seed, text, "timeout", None
    os.remove(path)
    if theirs is None:
        return seed, text, "skipped", None
    if ours is None:
        return seed, text, "humanav failed", theirs
    return seed, text, "ok" if ours == theirs else ("false alarm" if ours else "missed"), theirs


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--humanav", required=True)
    ap.add_argument("--clingo", default="/usr/bin/clingo")
    ap.add_argument("--seeds", default="0:300", help="FIRST:COUNT")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=20)
    args = ap.parse_args()
    if not (os.access(args.humanav, os.X_OK) and shutil.which(args.clingo)):
        print(f"SKIP: needs {args.humanav} and the clingo binary ({args.clingo})")
        return 77
    first, count = (int(x) for x in args.seeds.split(":"))
    work = tempfile.mkdtemp(prefix="humanav-safety-")
    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        results = list(pool.map(lambda s: check(s, args, work), range(first, first + count)))
    shutil.rmtree(work, ignore_errors=True)
    counts = {}
    bad = []
    for seed, text, status, theirs in results:
        counts[status] = counts.get(status, 0) + 1
        if status not in ("ok", "skipped"):
            bad.append((seed, text, status, theirs))
    for seed, text, status, theirs in bad[:20]:
        print(f"seed {seed}: {status} (clingo: {'unsafe' if theirs else 'safe'}): {text}")
    print(f"safety fuzz, seeds {first}..{first + count - 1}: " +
          ", ".join(f"{k} {v}" for k, v in sorted(counts.items())))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
