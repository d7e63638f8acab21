#!/usr/bin/env python3
"""Safety like clingo: generated rules whose only binding of X is an arithmetic term, checked by
`humanav check` ([unsafe-variable]) and by the clingo binary ("'X' is unsafe"); both must agree,
rule by rule: no false alarm, no missed unsafety.

  safety_fuzz.py --humanav build/humanav --clingo /usr/bin/clingo --seeds 0:300

Exit status: 0 all agree, 1 a disagreement, 77 when clingo or humanav is missing.
"""
import os
import random
import shutil
import subprocess
import sys
import tempfile

from fuzz_support import SKIP, missing_tools, parser, run_seeds, summary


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
    args = parser(__doc__).parse_args()
    skip = missing_tools(args)
    if skip:
        print(skip)
        return SKIP
    work = tempfile.mkdtemp(prefix="humanav-safety-")
    results = run_seeds(lambda s: check(s, args, work), args)
    shutil.rmtree(work, ignore_errors=True)
    bad = [r for r in results if r[2] not in ("ok", "skipped")]
    for seed, text, status, theirs in bad[:20]:
        print(f"seed {seed}: {status} (clingo: {'unsafe' if theirs else 'safe'}): {text}")
    print(summary("safety fuzz", args, (r[2] for r in results)))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
