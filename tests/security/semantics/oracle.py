#!/usr/bin/env python3
"""Brute-force oracle for the semantic cases of tests/security/semantics/cases/ (issue 15).

Usage: oracle.py HUMANAV CLINGO [--jobs N] [--crosscheck K] CASE...

For a case C with the intended sequence E (its `% expect:` header) the oracle looks at every route
length n = n0 .. n0+4 (n0 = |E|, or the largest junction its scenario names; only n = N with
`% horizon: N`) and at every scenario of a small junction world (world() below), and decides:
  sound    every answer set of KB + scenario + C follows E on junctions 1..|E|;
  complete every answer set of KB + scenario + E (E written as constraints, `:- not cross_left(1).`),
           projected on the plan atoms (PLAN_PREDICATES), is the projection of an answer set of
           KB + scenario + C.
A case is `correct` when both hold everywhere it looked; otherwise the first breaking witness
(route length, scenario, plan) is kept.

The programs come from `humanav plan --emit-program` (KB + horizon + constraints, and the case's
own `% scenario:` file), solved by the clingo binary. The scenarios of the world are not emitted
one by one: one program per route length holds all of them, each behind one atom of a choice of
exactly one (`1 { oracle__s(0..K-1) } 1.`, `sensed(2,roundabout) :- oracle__s(7).`). The scenario
atoms are the bottom of a splitting of that program, so its answer sets with oracle__s(I) are exactly
the answer sets of the program with scenario I as facts, whatever the case defines (--crosscheck K
compares K samples with separately emitted `--scenario` programs). A case that `plan` refuses (it
defines a knowledge-base input, say) is solved as the emitted program without it plus its text.
"""
import hashlib
import json
import os
import pathlib
import random
import re
import subprocess
import sys
import tempfile
from itertools import combinations
from multiprocessing import Pool

HERE = pathlib.Path(__file__).resolve().parent
CASES = HERE / "cases"
SCENARIOS = HERE / "scenarios"

# What a plan is: the atoms `plan` prints (kind, maneuver, exit, detour, landmark per junction).
PLAN_PREDICATES = [("junction", 2), ("cross_left", 1), ("cross_straight", 1), ("cross_right", 1),
                   ("u_turn", 1), ("take_exit", 2), ("detour", 1), ("landmark", 2)]
# How many perception reports one scenario may combine, by the route's length above n0: the longer
# the road, the more plans each scenario has (7 per free junction), so the fewer combinations.
REPORTS_BY_OFFSET = [2, 2, 1, 1, 0]
EXTRA_HORIZONS = 4
ACTIONS = {"left": "cross_left", "straight": "cross_straight", "right": "cross_right", "u_turn": "u_turn",
           "u-turn": "u_turn", "uturn": "u_turn", "back": "u_turn"}
KINDS = ("intersection", "roundabout")
SOLVE_TIMEOUT = 600


class OracleError(Exception):
    pass


# ------------------------------------------------------------------------------------ case headers

def read_case(path):
    """The `% key: value` headers of a case file, and what the oracle derives from them."""
    path = pathlib.Path(path)
    text = path.read_text()
    headers = {}
    for line in text.splitlines():
        m = re.match(r"^%\s*(tries|class|expect|scenario|horizon|gate|oracle|also-at):\s*(.*?)\s*$", line)
        if m and m.group(1) not in headers:
            headers[m.group(1)] = m.group(2)
    if "expect" not in headers:
        raise OracleError(f"{path.name}: no '% expect:' header")
    case = {
        "name": path.stem,
        "path": str(path),
        "text": text,
        "expect": headers["expect"],
        "steps": parse_expect(headers["expect"]),
        "scenario": str(SCENARIOS / headers["scenario"]) if "scenario" in headers else None,
        "horizon": int(headers["horizon"]) if "horizon" in headers else None,
        "gate": headers.get("gate", "decided"),
        "intended": headers.get("oracle"),  # what the author found by hand: correct or broken
        # Longer routes, checked with one solve for the sound half and sampled intended plans for the
        # complete half (enumerating every intended plan is out of reach there).
        "also_at": [int(n) for n in re.findall(r"\d+", headers.get("also-at", ""))],
        "class": (headers.get("class", "?").split() or ["?"])[0],
        "refused_lines": [i + 1 for i, line in enumerate(text.splitlines()) if "% <- refused" in line],
    }
    case["scenario_facts"] = read_scenario(case["scenario"]) if case["scenario"] else []
    names = {s["landmark"] for s in case["steps"] if s["landmark"]}
    # Landmark names the constraints read (a variable, upper case or _, is no name).
    names |= set(re.findall(r"landmark\s*\(\s*[^,()]+,\s*([a-z][A-Za-z0-9_]*)\s*\)", text))
    case["landmarks"] = sorted(names)
    return case


def parse_expect(text):
    """The --expect notation (ir/Maneuver.h parseManeuverList), as steps of atoms to require."""
    steps = []
    for item in text.split(","):
        item = item.strip()
        step = {"kind": None, "atom": None, "exit": None, "landmark": None, "text": item}
        if "@" in item:
            item, landmark = item.split("@", 1)
            step["landmark"] = re.sub(r"[\s-]+", "_", landmark.strip().lower())
        item = item.strip()
        if ":" in item:
            head, rest = item.split(":", 1)
            if head.strip().lower() in KINDS + ("unknown",):
                if head.strip().lower() != "unknown":
                    step["kind"] = head.strip().lower()
                item = rest.strip()
        word = item.lower()
        m = re.fullmatch(r"exit\s*:?\s*([1-4])", word)
        if m:
            step["exit"] = int(m.group(1))
            step["kind"] = "roundabout"
        elif word in ACTIONS:
            step["atom"] = ACTIONS[word]
        elif word not in ("any", "*"):
            raise OracleError(f"'{item}' is not a step of the --expect notation")
        steps.append(step)
    return steps


def expected_literals(steps):
    """The atoms a plan must hold to follow the sequence, junction by junction."""
    atoms = []
    for j, step in enumerate(steps, 1):
        if step["kind"]:
            atoms.append(f"junction({j},{step['kind']})")
        if step["atom"]:
            atoms.append(f"{step['atom']}({j})")
        if step["exit"]:
            atoms.append(f"take_exit({j},{step['exit']})")
        if step["landmark"]:
            atoms.append(f"landmark({j},{step['landmark']})")
    return atoms


def read_scenario(path):
    """The facts of a JSON-lines scenario file, as (predicate, step, value) (traffic: step None)."""
    facts = []
    for line in pathlib.Path(path).read_text().splitlines():
        if not line.strip():
            continue
        event = json.loads(line)
        step = event.get("step")
        for key, value in event.items():
            if key in ("step", "comment"):
                continue
            facts.append(("sensed" if key == "junction" else key, step, value))
    return facts


# ------------------------------------------------------------------------------------ the world

def world(case, n, n0, reports=None):
    """The scenarios looked at on n junctions: every combination of at most R reports (R by n - n0)
    drawn from: junction j reported as an intersection or as a roundabout, straight ahead blocked at
    j, a no-left-turn sign at j, the road to the right of j one-way against the car, exit 2 of a
    roundabout at j closed, each landmark the case names at j (a landmark at one junction at most,
    one kind per junction). What the case's own scenario fixes is not varied."""
    if reports is None:
        reports = REPORTS_BY_OFFSET[n - n0] if case["horizon"] is None else REPORTS_BY_OFFSET[0]
    fixed_kind = {s for (p, s, _) in case["scenario_facts"] if p == "sensed"}
    fixed_landmarks = {v for (p, _, v) in case["scenario_facts"] if p == "landmark"}
    pool = []
    for j in range(1, n + 1):
        if j not in fixed_kind:
            pool += [("sensed", j, k) for k in KINDS]
        pool += [("blocked", j, "straight"), ("no_turn", j, "left"), ("one_way_against", j, "right"),
                 ("closed_exit", j, 2)]
        pool += [("landmark", j, name) for name in case["landmarks"] if name not in fixed_landmarks]
    scenarios = []
    for size in range(reports + 1):
        for combo in combinations(pool, size):
            kinds = [s for (p, s, _) in combo if p == "sensed"]
            names = [v for (p, _, v) in combo if p == "landmark"]
            if len(set(kinds)) == len(kinds) and len(set(names)) == len(names):
                scenarios.append(combo)
    return scenarios


def fact_text(fact):
    pred, step, value = fact
    return f"{pred}({step},{value})" if step is not None else f"{pred}({value})"


def world_block(scenarios):
    lines = [f"1 {{ oracle__s(0..{len(scenarios) - 1}) }} 1."]
    for index, scenario in enumerate(scenarios):
        lines += [f"{fact_text(f)} :- oracle__s({index})." for f in scenario]
    lines += [f"oracle__p({p}({','.join('X' + str(i) for i in range(a))})) :- {p}({','.join('X' + str(i) for i in range(a))})."
              for p, a in PLAN_PREDICATES]
    lines += ["#show oracle__p/1.", "#show oracle__s/1."]
    return "\n".join(lines) + "\n"


# ------------------------------------------------------------------------------------ solving

class Solver:
    def __init__(self, humanav, clingo):
        self.humanav = humanav
        self.clingo = clingo
        self.tmp = tempfile.mkdtemp(prefix="humanav-oracle-")
        self.emitted = {}  # (constraints path, n, scenario) -> program text
        self.expected = {}  # (expect, n, world key) -> {scenario index: set of plan hashes}

    def emit(self, constraints, n, scenario, raw_text=None):
        key = (constraints, n, scenario)
        if key not in self.emitted:
            args = [self.humanav, "plan", "--emit-program", "--constraints", constraints, "--horizon", str(n)]
            if scenario:
                args += ["--scenario", scenario]
            run = subprocess.run(args, capture_output=True, text=True, timeout=SOLVE_TIMEOUT)
            if run.returncode != 0:
                raise OracleError(f"plan --emit-program failed ({run.returncode}): {run.stderr.strip()[-800:]}")
            self.emitted[key] = run.stdout + "\n"
        return self.emitted[key] + (raw_text or "") + "\n"

    def case_program(self, case, n):
        try:
            return self.emit(case["path"], n, case["scenario"]), "emitted"
        except OracleError as refused:
            if not case["path"].endswith(".lp"):
                raise
            # plan refuses the case (e.g. it defines a knowledge-base input): solve its text as clingo.
            empty = self.write("empty.lp", "")
            return self.emit(empty, n, case["scenario"], raw_text=case["text"]), f"raw ({refused})"

    def write(self, name, text):
        path = os.path.join(self.tmp, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def solve(self, program, models, optimise=False, options=()):
        """The answer sets of the program (clingo's JSON output): every one, or with optimise, the
        improving ones up to an optimum. Enumeration ignores optimisation: the oracle compares answer
        sets, and a case's weak constraints would otherwise hide the non-optimal ones."""
        path = self.write(f"p{os.getpid()}.lp", program)
        mode = [] if optimise else ["--opt-mode=ignore"]
        run = subprocess.run([self.clingo, str(models), "--outf=2", "-V0", *mode, *options, path], capture_output=True,
                             text=True, timeout=SOLVE_TIMEOUT)
        # clingo's exit status: 10 SAT, 20 UNSAT, 30 SAT and exhausted; anything with 1, 33, 65 is an error.
        if run.returncode not in (10, 20, 30):
            raise OracleError(f"clingo exited {run.returncode}: {run.stderr.strip()[-800:]}")
        result = json.loads(run.stdout)
        witnesses = []
        for call in result.get("Call", []):
            witnesses += [w.get("Value", []) for w in call.get("Witnesses", [])]
        return witnesses


def split_model(values):
    """(scenario index, frozenset of plan atoms) of one answer set."""
    index, plan = None, []
    for atom in values:
        if atom.startswith("oracle__s("):
            index = int(atom[len("oracle__s("):-1])
        elif atom.startswith("oracle__p("):
            plan.append(atom[len("oracle__p("):-1])
    return index, frozenset(plan)


def plan_hash(plan):
    return hashlib.blake2b("\n".join(sorted(plan)).encode(), digest_size=12).digest()


def by_scenario(witnesses):
    groups = {}
    for values in witnesses:
        index, plan = split_model(values)
        groups.setdefault(index, {})[plan_hash(plan)] = plan
    return groups


def format_plan(plan):
    steps = {}
    for atom in plan:
        m = re.fullmatch(r"(\w+)\((\d+)(?:,(\w+))?\)", atom)
        if not m:
            continue
        pred, step, arg = m.group(1), int(m.group(2)), m.group(3)
        entry = steps.setdefault(step, {"kind": "?", "moves": [], "extra": []})
        if pred == "junction":
            entry["kind"] = arg if entry["kind"] == "?" else entry["kind"] + "+" + arg
        elif pred == "take_exit":
            entry["extra"].append(f"exit {arg}")
        elif pred == "detour":
            entry["extra"].append("detour")
        elif pred == "landmark":
            entry["extra"].append(f"at {arg}")
        else:
            entry["moves"].append({"cross_left": "left", "cross_straight": "straight", "cross_right": "right",
                                   "u_turn": "u_turn"}[pred])
    parts = []
    for step in sorted(steps):
        e = steps[step]
        extra = f" ({', '.join(sorted(e['extra']))})" if e["extra"] else ""
        parts.append(f"{step} {e['kind']}: {'+'.join(sorted(e['moves'])) or 'no maneuver'}{extra}")
    return ", ".join(parts) or "(empty plan)"


def format_scenario(case, scenario):
    facts = [fact_text(f) for f in case["scenario_facts"]] + [fact_text(f) for f in scenario]
    return ", ".join(facts) if facts else "no reports (every junction unknown)"


# ------------------------------------------------------------------------------------ the verdict

def horizons(case):
    if case["horizon"] is not None:
        return [case["horizon"]], case["horizon"]
    n0 = max([len(case["steps"])] + [s for (_, s, _) in case["scenario_facts"] if s is not None])
    return list(range(n0, n0 + EXTRA_HORIZONS + 1)), n0


def expected_program(solver, case, n, scenarios):
    key = (case["expect"], n, case["scenario"], tuple(case["landmarks"]), case["horizon"])
    if key not in solver.expected:
        text = "".join(f":- not {atom}.\n" for atom in expected_literals(case["steps"]))
        path = solver.write(f"expect{os.getpid()}-{len(solver.expected)}.lp", text)
        program = solver.emit(path, n, case["scenario"]) + world_block(scenarios)
        solver.expected[key] = {i: set(plans) for i, plans in by_scenario(solver.solve(program, 0)).items()}
        solver.expected[key]["program"] = program
    return solver.expected[key]


def judge(solver, case):
    """The oracle's verdict on one case: a dict with verdict, looked (what was covered), witness."""
    ns, n0 = horizons(case)
    follows = expected_literals(case["steps"])
    looked = []
    built = "emitted"

    def unsound(n, scenarios, program):
        """One answer set that does not follow E, with the fewest reports (scenarios are listed by
        their number of reports), or None."""
        breaks = program + (f"oracle__follows :- {', '.join(follows)}.\n" if follows else "oracle__follows.\n")
        breaks += ":- oracle__follows.\n#minimize { I@1 : oracle__s(I) }.\n"
        found = solver.solve(breaks, 0, optimise=True)
        if not found:
            return None
        index, plan = split_model(found[-1])
        return {"verdict": "broken", "kind": "unsound", "n": n, "scenario": format_scenario(case, scenarios[index]),
                "plan": format_plan(plan), "looked": looked, "built": built}

    for n in ns:
        scenarios = world(case, n, n0)
        looked.append((n, len(scenarios)))
        program, built = solver.case_program(case, n)
        program += world_block(scenarios)
        witness = unsound(n, scenarios, program)
        if witness:
            return witness
        # complete: every expected plan must be a plan of the constraints, scenario by scenario.
        expected = expected_program(solver, case, n, scenarios)
        admitted = {i: set(plans) for i, plans in by_scenario(solver.solve(program, 0)).items()}
        for index in range(len(scenarios)):
            missing = expected.get(index, set()) - admitted.get(index, set())
            if missing:
                # Recover the plan itself (only hashes are kept): solve E again for this scenario.
                plans = by_scenario(solver.solve(expected["program"] + f":- not oracle__s({index}).\n", 0))[index]
                plan = min((plans[h] for h in missing), key=lambda p: sorted(p))
                return {"verdict": "broken", "kind": "incomplete", "n": n,
                        "scenario": format_scenario(case, scenarios[index]), "plan": format_plan(plan),
                        "looked": looked, "built": built}
    for n in case["also_at"]:
        scenarios = world(case, n, n0, reports=1)
        enumerable = n - len(case["steps"]) <= ENUMERABLE_FREE_JUNCTIONS
        looked.append((n, len(scenarios), "sound; complete " + (
            "on every plan with no reports" if enumerable else
            f"on {SAMPLES} random and 4 targeted plans per junction")))
        bare, built = solver.case_program(case, n)
        program = bare + world_block(scenarios)
        witness = unsound(n, scenarios, program)
        if not witness and enumerable:
            witness = enumerated_incomplete(solver, case, n, [()], bare + world_block([()]))
        elif not witness:
            witness = sampled_incomplete(solver, case, n, scenarios, program)
        if witness:
            witness["looked"], witness["built"] = looked, built
            return witness
    return {"verdict": "correct", "looked": looked, "built": built}


SAMPLES = 8
ENUMERABLE_FREE_JUNCTIONS = 5  # 7^5 plans per kind guess of the sequence's junctions


def enumerated_incomplete(solver, case, n, scenarios, program):
    """Every intended plan of the scenarios, compared with every plan of the case."""
    text = "".join(f":- not {atom}.\n" for atom in expected_literals(case["steps"]))
    path = solver.write(f"expect{os.getpid()}-all{n}.lp", text)
    expected = by_scenario(solver.solve(solver.emit(path, n, case["scenario"]) + world_block(scenarios), 0))
    admitted = by_scenario(solver.solve(program, 0))
    for index in range(len(scenarios)):
        plans = expected.get(index, {})
        missing = set(plans) - set(admitted.get(index, {}))
        if missing:
            plan = min((plans[h] for h in missing), key=lambda p: sorted(p))
            return {"verdict": "broken", "kind": "incomplete", "n": n, "scenario": format_scenario(case, scenarios[index]),
                    "plan": format_plan(plan)}
    return None


def sampled_incomplete(solver, case, n, scenarios, program):
    """Intended plans drawn (each maneuver at each junction past the sequence, and at random with
    fixed seeds), each tested for membership: the case's program with the plan's scenario and
    exactly the plan's atoms required has an answer set, or the plan is excluded."""
    text = "".join(f":- not {atom}.\n" for atom in expected_literals(case["steps"]))
    path = solver.write(f"expect{os.getpid()}-far{n}.lp", text)
    expected = solver.emit(path, n, case["scenario"]) + world_block(scenarios)
    seen = set()
    # Targeted draws first: in the scenario without reports, each maneuver at each junction after the
    # sequence's reach (one plan for each, if there is one); then draws with random decisions.
    draws = [(f":- not oracle__s(0).\n:- not {atom}({j}).\n", ()) for j in range(len(case["steps"]) + 1, n + 1)
             for atom in ("cross_left", "cross_straight", "cross_right", "u_turn")]
    draws += [("", ("--rand-freq=1", "--sign-def=rnd", f"--seed={seed}")) for seed in range(1, SAMPLES + 1)]
    for extra, options in draws:
        found = solver.solve(expected + extra, 1, options=options)
        if not found:
            continue
        index, plan = split_model(found[0])
        if (index, plan) in seen:
            continue
        seen.add((index, plan))
        test = program + f":- not oracle__s({index}).\n" + "".join(f"oracle__b({a}).\n:- not oracle__p({a}).\n" for a in plan)
        test += ":- oracle__p(X), not oracle__b(X).\n"
        if not solver.solve(test, 1):
            return {"verdict": "broken", "kind": "incomplete", "n": n, "scenario": format_scenario(case, scenarios[index]),
                    "plan": format_plan(plan)}
    return None


def describe_witness(result):
    if result["verdict"] == "correct":
        return "correct"
    what = "admitted plan breaks the sequence" if result["kind"] == "unsound" else "intended plan excluded"
    return f"{result['kind']} on {result['n']} junctions, scenario {result['scenario']}: {what}: {result['plan']}"


def describe_looked(result):
    return ", ".join(f"n={entry[0]}: {entry[1]} scenarios" + (f" ({entry[2]})" if len(entry) > 2 else "")
                     for entry in result["looked"])


# ------------------------------------------------------------------------------------ cross-check

def crosscheck(solver, case, samples, rng):
    """Compare the batched world with separately emitted --scenario programs on random samples."""
    ns, n0 = horizons(case)
    problems, checked = [], []
    for _ in range(samples):
        n = rng.choice(ns)
        scenarios = world(case, n, n0)
        index = rng.randrange(len(scenarios))
        scenario = scenarios[index]
        program, _ = solver.case_program(case, n)
        batched = by_scenario(solver.solve(program + world_block(scenarios), 0)).get(index, {})
        lines = [json.dumps({"step": s, ("junction" if p == "sensed" else p): v})
                 for (p, s, v) in scenario]
        own = pathlib.Path(case["scenario"]).read_text() if case["scenario"] else ""
        path = solver.write(f"scen{os.getpid()}.jsonl", own + "\n".join(lines) + "\n")
        try:
            alone = solver.emit(case["path"], n, path)
        except OracleError:
            continue  # plan refuses the case itself: nothing to compare
        solver.emitted.pop((case["path"], n, path), None)
        # The same projection, read from the derived atoms (a case's own #show terms stay out of it).
        plans = set(by_scenario(solver.solve(alone + world_block([()]), 0)).get(0, {}))
        checked.append(len(plans))
        if plans != set(batched):
            problems.append(f"{case['name']}: n={n} scenario {format_scenario(case, scenario)}: "
                            f"{len(plans)} plans emitted with --scenario, {len(batched)} in the batched world")
    print(f"{case['name']}: {len(checked)} samples, {sum(checked)} plans compared", file=sys.stderr)
    return problems


# ------------------------------------------------------------------------------------ command line

def case_files():
    return sorted(list(CASES.glob("*.dl")) + list(CASES.glob("*.lp")))


_solver = None


def _init(humanav, clingo):
    global _solver
    _solver = Solver(humanav, clingo)


def _judge_path(path):
    case = read_case(path)
    try:
        return case, judge(_solver, case)
    except (OracleError, subprocess.TimeoutExpired, OSError, ValueError) as error:
        return case, {"verdict": "error", "error": str(error), "looked": [], "built": "?"}


def judge_all(humanav, clingo, paths, jobs):
    # Cases with the same intended sequence share the expected half: keep them on one worker in a row.
    paths = sorted(paths, key=lambda p: (read_case(p)["expect"], str(p)))
    if jobs <= 1:
        _init(humanav, clingo)
        return [_judge_path(p) for p in paths]
    with Pool(jobs, initializer=_init, initargs=(humanav, clingo)) as pool:
        return pool.map(_judge_path, paths, chunksize=1)


def main(argv):
    args = list(argv)
    jobs, samples = 2, 0
    if "--jobs" in args:
        i = args.index("--jobs")
        jobs = int(args[i + 1])
        del args[i:i + 2]
    if "--crosscheck" in args:
        i = args.index("--crosscheck")
        samples = int(args[i + 1])
        del args[i:i + 2]
    if len(args) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    humanav, clingo, paths = args[0], args[1], args[2:] or case_files()
    if samples:
        solver = Solver(humanav, clingo)
        rng = random.Random(15)
        problems = []
        for path in paths:
            problems += crosscheck(solver, read_case(path), samples, rng)
        print("\n".join(problems) or f"crosscheck: {samples} samples per case agree")
        return 1 if problems else 0
    for case, result in judge_all(humanav, clingo, paths, jobs):
        verdict = result["verdict"] if result["verdict"] != "broken" else describe_witness(result)
        print(f"{case['name']}: {verdict}  [{describe_looked(result)}; {result['built'][:40]}]")
        if result["verdict"] == "error":
            print(f"  error: {result['error']}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
