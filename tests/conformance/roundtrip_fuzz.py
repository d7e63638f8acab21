#!/usr/bin/env python3
"""Round-trip fuzzing of the emitters with the clingo binary as the oracle.

Generates random clingo programs (pools, intervals, arithmetic with edge integers, comparisons,
aggregates, choice, disjunction, negation, weak constraints), emits each through
`humanav emit --to clingo` (and through `--to dlv` and back with `--from dlv --to clingo` where DLV
can say it), solves the original and every emitted program with clingo, and compares the answer
sets (the optimal ones for optimisation problems). A refusal by humanav is fine when it is a located
error with exit status 1; a crash, a hang or different answer sets are failures.

  roundtrip_fuzz.py --humanav build/humanav --clingo /usr/bin/clingo --seeds 0:300
  roundtrip_fuzz.py ... --seeds 1000:50000 --keep-going   (the long run: scripts/fuzz-roundtrip.sh)
  roundtrip_fuzz.py ... --print 17                        (show the program of seed 17)

Exit status: 0 all agree, 1 a mismatch or crash, 77 when clingo or humanav is missing.
"""
import json
import os
import random
import re
import shutil
import sys
import tempfile

from fuzz_support import SKIP, missing_tools, parser, run, run_seeds, summary

EDGE_INTS = [0, 1, 2, 3, -1, -2, 2147483647, -2147483648, 2147483646, 65536, 46340, 46341]
CONSTANTS = ["a", "b", "c"]
VARS = ["X", "Y", "Z"]


class Gen:
    """One random program. Domains stay tiny so that grounding and enumeration stay cheap."""

    def __init__(self, seed):
        self.r = random.Random(seed)
        self.optimising = False

    def pick(self, xs):
        return self.r.choice(xs)

    def chance(self, p):
        return self.r.random() < p

    def small(self):
        return str(self.r.randint(-2, 4))

    def integer(self):
        return str(self.pick(EDGE_INTS)) if self.chance(0.08) else self.small()

    def ground_term(self, depth=0):
        k = self.r.randint(0, 9 if depth < 2 else 3)
        if k <= 2:
            return self.integer()
        if k == 3:
            return self.pick(CONSTANTS)
        if k == 4:
            return "(" + ";".join(self.ground_term(depth + 1) for _ in range(self.r.randint(2, 3))) + ")"
        if k == 5:
            return "f(" + self.ground_term(depth + 1) + ")"
        if k == 6:
            return "(" + self.ground_term(depth + 1) + "," + self.ground_term(depth + 1) + ")"
        op = self.pick(["+", "-", "*", "/", "\\", "**", "&", "?", "^"])
        return "(" + self.arith(depth + 1) + op + self.arith(depth + 1) + ")"

    def arith(self, depth=0, variables=()):
        k = self.r.randint(0, 7 if depth < 2 else 2)
        if k <= 1 or (k == 2 and not variables):
            return self.integer()
        if k == 2:
            return self.pick(variables)
        if k == 3:
            return "-" + self.arith(depth + 1, variables)
        if k == 4:
            return "|" + self.arith(depth + 1, variables) + "|"
        if k == 5:
            return "(" + self.arith(depth + 1, variables) + ";" + self.arith(depth + 1, variables) + ")"
        op = self.pick(["+", "-", "*", "/", "\\", "**"])
        return "(" + self.arith(depth + 1, variables) + op + self.arith(depth + 1, variables) + ")"

    def fact_arg(self):
        k = self.r.randint(0, 5)
        if k == 0:
            lo = self.r.randint(-1, 2)
            return f"{lo}..{lo + self.r.randint(0, 2)}"
        if k == 1:
            return "(" + ";".join(self.pick(CONSTANTS + ["1", "2"]) for _ in range(2)) + ")"
        if k == 2:
            return self.pick(CONSTANTS)
        return self.small()

    def compare(self, variables):
        op = self.pick(["=", "!=", "<", "<=", ">", ">="])
        lhs = self.arith(1, variables)
        rhs = self.arith(1, variables) if self.chance(0.7) else self.ground_term(1)
        return f"{lhs} {op} {rhs}" if self.chance(0.5) else f"{rhs} {op} {lhs}"

    def aggregate(self, variables):
        fn = self.pick(["#count", "#sum", "#min", "#max", "#sum+"])
        elems = []
        for _ in range(self.r.randint(1, 2)):
            v = self.pick(VARS)
            pred = self.pick(["d", "e"])
            weight = v if self.chance(0.7) else self.arith(1, (v,))
            cond = f"{pred}({v})" + (", not e(" + v + ")" if self.chance(0.3) else "")
            elems.append(f"{weight},{v} : {cond}" if self.chance(0.6) else f"{weight} : {cond}")
        body = f"{fn}{{ {'; '.join(elems)} }}"
        guard = self.pick(["<", "<=", "=", "!=", ">", ">="])
        bound = self.arith(1, variables) if variables and self.chance(0.5) else self.arith(1)
        if self.chance(0.5):
            return f"{bound} {guard} {body}"
        return f"{body} {guard} {bound}"

    def body(self, allow_vars=True):
        lits = []
        variables = []
        if allow_vars:
            for v in self.r.sample(VARS, self.r.randint(0, 2)):
                lits.append(f"{self.pick(['d', 'e', 'p'])}({v})")
                variables.append(v)
        for _ in range(self.r.randint(0, 2)):
            k = self.r.randint(0, 4)
            if k == 0:
                lits.append("not " + self.atom(variables))
            elif k == 1:
                lits.append(self.compare(variables))
            elif k == 2:
                lits.append(self.aggregate(variables))
            elif k == 3:
                lits.append(self.atom(variables))
            else:
                lits.append(f"{self.pick(VARS[:1])} = {self.arith(1, variables)}" if not variables else
                            f"{variables[0]} != {self.arith(1, variables)}")
        return lits, variables

    def atom(self, variables):
        pred = self.pick(["p", "q", "s", "d", "e"])
        arg = self.pick(variables) if variables and self.chance(0.6) else self.ground_term(1)
        return f"{pred}({arg})"

    def bound_vars(self, lits):
        # A variable is only used in heads when a positive domain atom of the body binds it.
        return [v for v in VARS if any(l == f"{p}({v})" for l in lits for p in ("d", "e", "p"))]

    def rule(self):
        lits, _ = self.body()
        bound = self.bound_vars(lits)
        # `X = t` literals may bind X too, but only plain domain atoms count here: the rule stays safe.
        lits = [l for l in lits if not any(v in l for v in VARS if v not in bound)]
        head_var = self.pick(bound) if bound else None
        arg = head_var if head_var and self.chance(0.6) else self.ground_term(1)
        k = self.r.randint(0, 5)
        if k == 0:
            head = f"q({arg}) | s({self.ground_term(1)})" if self.chance(0.5) else f"q({arg}); r"
        elif k == 1:
            lo = self.pick(["", "0 <= ", "1 ", "(0;1) "])
            hi = self.pick(["", " 1", " <= 2", " (1;2)"])
            head = f"{lo}{{ q({arg}); s({self.ground_term(1)}) }}{hi}"
        elif k == 2:
            head = ""
        else:
            head = f"{self.pick(['q', 's', 'p'])}({arg})"
        text = head
        if lits:
            text += (" :- " if head else ":- ") + ", ".join(lits)
        elif not head:
            return None
        return text + "."

    def weak(self):
        lits, _ = self.body()
        bound = self.bound_vars(lits)
        lits = [l for l in lits if not any(v in l for v in VARS if v not in bound)]
        if not lits:
            lits = ["q(1)"]
        self.optimising = True
        weight = self.pick(bound) if bound and self.chance(0.4) else self.arith(1)
        terms = "".join("," + v for v in bound)
        level = self.pick(["", "@1", "@2", "@(1;2)"])
        return f":~ {', '.join(lits)}. [{weight}{level}{terms}]"

    def program(self):
        lines = ["d(0..2).", "e(1;3)."]
        lines.append(f"{{ p({self.fact_arg()}) }}.")
        for _ in range(self.r.randint(0, 2)):
            lines.append(f"{self.pick(['p', 'q', 's'])}({self.fact_arg()}).")
        for _ in range(self.r.randint(1, 4)):
            rule = self.rule()
            if rule:
                lines.append(rule)
        if self.chance(0.3):
            lines.append(self.weak())
        if self.chance(0.15):
            lines.append(f"#show q/1. #show {self.pick(['s/1', 'r/0', 'p/1'])}.")
        if self.chance(0.1):
            lines.append(f"#show {self.ground_term(1)} : {self.atom([])}.")
        return "\n".join(lines) + "\n"


def answer_sets(clingo, path, optimising, timeout):
    """The answer sets clingo finds (optimal ones when optimising) as a sorted list, or None."""
    cmd = [clingo, "0", "--outf=2", "-W", "none", path]
    if optimising:
        cmd.insert(2, "--opt-mode=optN")
    code, out, err = run(cmd, timeout)
    if code is None or code >= 33 or code < 0:  # a clingo error (65), a signal or a timeout
        return None
    doc = json.loads(out)
    models = []
    costs = []
    for call in doc.get("Call", []):
        for w in call.get("Witnesses", []):
            models.append(" ".join(sorted(w["Value"])))
            costs.append(w.get("Costs", []))
    if optimising and models:
        best = doc.get("Models", {}).get("Costs")
        if best is not None:
            models = [m for m, c in zip(models, costs) if c == best]
    return sorted(set(models))


def check_seed(seed, args, work):
    gen = Gen(seed)
    text = gen.program()
    d = os.path.join(work, str(seed))
    os.makedirs(d, exist_ok=True)
    orig = os.path.join(d, "orig.lp")
    with open(orig, "w") as f:
        f.write(text)
    expected = answer_sets(args.clingo, orig, gen.optimising, args.timeout)
    result = {"seed": seed, "status": "ok", "program": text}
    if expected is None:
        result["status"] = "skipped"  # clingo itself refuses or crashes on it: nothing to compare
        shutil.rmtree(d, ignore_errors=True)
        return result
    paths = [("clingo", [args.humanav, "emit", "--to", "clingo", "-o", os.path.join(d, "out.lp"), orig],
              os.path.join(d, "out.lp"))]
    if args.dlv:
        paths.append(("dlv", [args.humanav, "emit", "--to", "dlv", "-o", os.path.join(d, "out.dl"), orig], None))
    for name, cmd, emitted in paths:
        code, out, err = run(cmd, args.timeout)
        if code is None or code >= 128 or code < 0:
            result.update(status="crash", path=name, detail=f"emit exit {code}: {err[-2000:]}")
            return result
        if code != 0:
            if code != 1 or "error" not in err:
                result.update(status="crash", path=name, detail=f"emit exit {code} without an error: {err[-2000:]}")
                return result
            continue  # refused with a diagnostic: fine
        shown = None  # DLV's -filter: the predicates a DLV user would see
        if name == "dlv":
            m = re.search(r"-filter=([A-Za-z0-9_,]+)", err)
            if m:
                shown = set(m.group(1).split(","))
            back = os.path.join(d, "back.lp")
            code, out, err = run([args.humanav, "emit", "--from", "dlv", "--to", "clingo", "-o", back,
                                  os.path.join(d, "out.dl")], args.timeout)
            if code != 0:
                result.update(status="mismatch", path="dlv",
                              detail=f"humanav cannot read its own DLV back (exit {code}): {err[-2000:]}")
                return result
            emitted = back
        got = answer_sets(args.clingo, emitted, gen.optimising, args.timeout)
        if shown is not None and got is not None:
            got = sorted({" ".join(sorted(a for a in model.split() if re.split(r"[(]", a)[0] in shown))
                          for model in got})
        if got != expected:
            with open(emitted) as f:
                result.update(status="mismatch", path=name, emitted=f.read(), expected=expected, got=got)
            return result
    shutil.rmtree(d, ignore_errors=True)
    return result


def main():
    ap = parser(__doc__)
    ap.add_argument("--work", default=None)
    ap.add_argument("--no-dlv", dest="dlv", action="store_false", help="skip the DLV round trip")
    ap.add_argument("--keep-going", action="store_true", help="report every failure, not only the first ten")
    ap.add_argument("--print", type=int, default=None, help="print the program of one seed and exit")
    args = ap.parse_args()
    if args.print is not None:
        sys.stdout.write(Gen(args.print).program())
        return 0
    skip = missing_tools(args)
    if skip:
        print(skip)
        return SKIP
    work = args.work or tempfile.mkdtemp(prefix="humanav-rtfuzz-")
    os.makedirs(work, exist_ok=True)
    results = run_seeds(lambda s: check_seed(s, args, work), args)
    failures = [r for r in results if r["status"] in ("crash", "mismatch")]
    for r in failures[: None if args.keep_going else 10]:
        print(f"=== seed {r['seed']}: {r['status']} ({r.get('path')})")
        print(r["program"], end="")
        if "detail" in r:
            print("--- " + r["detail"])
        if "emitted" in r:
            print("--- emitted:\n" + r["emitted"], end="")
            print(f"--- clingo on the original: {r['expected']}\n--- clingo on the emitted: {r['got']}")
    print(summary("round-trip fuzz", args, (r["status"] for r in results)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
