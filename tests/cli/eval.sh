# `humanav eval`: the paper-style table over the recorded replies written for tests
# (tests/data/replies, see its README), in md, csv and json, against golden files; the semantic
# verdicts proven with the clingo binary; hostile inputs (a file as --responses, a binary reply, a
# 50 MB reply, a broken suite line, a missing reply) give rows or clear errors, never a crash.
# Regenerate the golden files with HUMANAV_UPDATE_GOLDEN=1 after checking the difference by hand.
. "$(dirname "$0")/lib.sh"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
cd "$ROOT" || exit 1
SUITE=tests/data/paper-suite.tsv
REPLIES=tests/data/replies
GOLDEN=tests/data/eval

golden() {  # golden NAME FILE: FILE equals $GOLDEN/NAME
  if [ -n "${HUMANAV_UPDATE_GOLDEN:-}" ]; then cp "$2" "$GOLDEN/$1"; return; fi
  diff -u "$GOLDEN/$1" "$2" >"$WORK/diff" || { fail "eval output differs from $GOLDEN/$1"; head -40 "$WORK/diff"; }
}

# --- the three formats against their golden files (piped: no progress bar on stderr)
expect_exit 0 "$HUMANAV" eval "$SUITE" --responses "$REPLIES" --jobs 2
golden paper.md "$WORK/out"
expect_empty "$WORK/err"
expect_exit 0 "$HUMANAV" eval "$SUITE" --responses "$REPLIES" --format csv --jobs 1
golden paper.csv "$WORK/out"
expect_exit 0 "$HUMANAV" eval "$SUITE" --responses "$REPLIES" --format json -o "$WORK/eval.json"
expect_empty "$WORK/out"
expect_json "$WORK/eval.json"
# --jobs does not change the result; nor does running in-process.
expect_exit 0 "$HUMANAV" eval "$SUITE" --responses "$REPLIES" --format csv --jobs 3 --no-isolation
golden paper.csv "$WORK/out"

if have_python; then
  python3 - "$WORK/eval.json" <<'PY' || fail "eval JSON differs from the documented shape or the expected verdicts"
import json, sys
doc = json.load(open(sys.argv[1]))
assert set(doc) == {"suite", "responses", "source", "models", "instructions", "rows", "summary"}, set(doc)
assert doc["models"] == ["fixture-broken", "fixture-fixable", "fixture-good"], doc["models"]
assert [i["id"] for i in doc["instructions"]] == ["ID0", "ID1", "ID2", "ID3"]
rows = {(r["model"], r["id"]): r for r in doc["rows"]}
assert len(rows) == 12
for r in doc["rows"]:
    assert {"id", "model", "instruction", "expected", "file", "status", "message", "rounds", "before", "after",
            "changes", "assessment"} == set(r), set(r)
    assert r["rounds"] == 0
def verdicts(model, i):
    r = rows[(model, i)]
    return (r["before"]["syntax_valid"], r["before"]["semantic_correct"],
            r["after"]["syntax_valid"], r["after"]["semantic_correct"])
for i in ["ID0", "ID1", "ID2", "ID3"]:
    assert verdicts("fixture-good", i) == (True, True, True, True), i
# fixable: wrong as written, correct after the repairs
assert verdicts("fixture-fixable", "ID0") == (False, False, True, True)      # missing period
assert verdicts("fixture-fixable", "ID2")[1:] == (False, True, True)         # wrong predicate name
for i in ["ID1", "ID3"]:
    assert verdicts("fixture-fixable", i)[1] is False and verdicts("fixture-fixable", i)[3] is True, i
assert "missing-period" in rows[("fixture-fixable", "ID0")]["before"]["diagnostics"]
assert "undefined-predicate" in rows[("fixture-fixable", "ID2")]["before"]["diagnostics"]
# dialect mixing: the reply says clingo and uses DLV's #succ; the repairs write clingo
assert "dialect-feature" in rows[("fixture-fixable", "ID1")]["before"]["diagnostics"]
assert rows[("fixture-fixable", "ID1")]["assessment"]["claimed"] == "clingo"
assert rows[("fixture-fixable", "ID1")]["assessment"]["repaired"]["dialect"] == "clingo"
assert "prolog-syntax" in rows[("fixture-fixable", "ID3")]["before"]["diagnostics"]
# broken: stays wrong, with the reason
assert rows[("fixture-broken", "ID0")]["after"]["verdict"] == "inconsistent"
assert rows[("fixture-broken", "ID1")]["after"]["verdict"] == "wrong"
assert rows[("fixture-broken", "ID1")]["assessment"]["repaired"]["counterexample"] is not None
assert verdicts("fixture-broken", "ID2") == (False, False, False, False)
assert rows[("fixture-broken", "ID3")]["status"] == "missing"
assert rows[("fixture-broken", "ID3")]["before"] is None
summary = {s["model"]: s for s in doc["summary"]}
assert summary["fixture-good"]["semantic_correct"] == 4
assert summary["fixture-broken"]["unavailable"] == 1
assert summary["fixture-fixable"]["semantic_correct"] == 0 and summary["fixture-fixable"]["semantic_correct_repaired"] == 4
PY
fi

# --- the verdicts proven with the clingo binary: for every assessed stage that parsed, the answer
# sets of KB + scenario + the stage's code equal those of KB + scenario + the expected sequence
# written as plain constraints on routes of |E| and of |E|+1 junctions, exactly when eval says
# "semantically correct". verify judges every route length from |E| on; |E|+1 is where "exactly one
# left" style replies (the paper's Listing 1) part from the sequence, so one longer route is the
# least the oracle must look at. (#show lines are dropped: they change what is printed, not the
# answer sets; atoms of the reply's own predicates are projected away.)
if command -v "$CLINGO" >/dev/null 2>&1 && have_python; then
  python3 - "$WORK/eval.json" "$HUMANAV" "$CLINGO" "$WORK" <<'PY' || fail "a semantic verdict disagrees with clingo"
import json, subprocess, sys, os
doc, humanav, clingo, work = json.load(open(sys.argv[1])), sys.argv[2], sys.argv[3], sys.argv[4]
scenarios = {i["id"]: i["scenario"] for i in doc["instructions"]}
def oracle(expected):
    out = []
    for n, step in enumerate(expected.split(","), 1):
        kind, _, move = step.rpartition(":")
        if kind: out.append(f":- not junction({n},{kind}).")
        out.append(f":- not cross_{move}({n}).")
    return "\n".join(out) + "\n"
import re
def answer_sets(program_text, dialect, horizon, scenario, keep=None):
    path = os.path.join(work, "oracle.lp")
    open(path, "w").write(re.sub(r"(?m)^\s*#show\b[^\n]*$", "", program_text))
    args = [humanav, "plan", "--emit-program", "--constraints", path, "--from", dialect, "--horizon", str(horizon)]
    if scenario:
        spath = os.path.join(work, "oracle.jsonl"); open(spath, "w").write(scenario); args += ["--scenario", spath]
    program = subprocess.run(args, capture_output=True, text=True)
    assert program.returncode == 0, program.stderr
    res = subprocess.run([clingo, "0", "--outf=2"], input=program.stdout, capture_output=True, text=True)
    calls = json.loads(res.stdout)["Call"]
    name = lambda atom: atom.split("(")[0]
    return sorted({tuple(sorted(a for a in w["Value"] if keep is None or name(a) in keep))
                   for c in calls for w in c.get("Witnesses", [])})
checked = 0
wanted = {}
for r in doc["rows"]:
    if r["status"] != "assessed": continue
    a = r["assessment"]
    for stage in ("reply", "repaired"):
        s = a[stage]
        if not s["syntax_valid"]: continue
        same = True
        for horizon in (a["horizon"], a["horizon"] + 1):
            key = (r["expected"], horizon, r["id"])
            if key not in wanted:
                wanted[key] = answer_sets(oracle(r["expected"]), "clingo", horizon, scenarios[r["id"]])
            want = wanted[key]
            assert want, (r["id"], horizon)
            kb = {atom.split("(")[0] for model in want for atom in model}
            got = answer_sets(s["code"], s["dialect"], horizon, scenarios[r["id"]], kb)
            same = same and got == want
        assert same == s["semantic_correct"], (r["model"], r["id"], stage)
        checked += 1
assert checked >= 15, checked
print(f"{checked} verdicts agree with clingo")
PY
else
  echo "SKIP: clingo or python3 missing; the verdicts were not cross-checked"
fi

# --- the progress bar: on a terminal (a pseudo-terminal from script(1)), not when piped (above).
if command -v script >/dev/null 2>&1; then
  script -qec "$HUMANAV eval $SUITE --responses $REPLIES --format csv -o $WORK/tty.csv" /dev/null >"$WORK/tty" 2>&1
  expect_contains "$WORK/tty" "12/12 replies"
  golden paper.csv "$WORK/tty.csv"
else
  echo "SKIP: script(1) missing; the progress bar on a terminal was not checked"
fi

# --- hostile inputs
mkdir -p "$WORK/r/m1" "$WORK/r/m2/ID1.md"
printf 'ID0\tGo straight at the first junction, then turn right.\tstraight,right\nID1\tturn left\tleft\nID2\tturn right\tright\n' >"$WORK/suite.tsv"
printf '\x7fELF\x00\x00\x01\x02:- \xff\xfe\x00' >"$WORK/r/m1/ID0.md"             # binary
head -c 50000000 /dev/zero | tr '\0' 'a' >"$WORK/r/m1/ID1.md"                    # 50 MB
printf ':- not cross_right(1).\n' >"$WORK/r/m1/ID2.lp"
printf ':- not cross_right(1).\n' >"$WORK/r/m2/ID2.lp"
printf '%% the same id twice\n:- not cross_right(1).\n' >"$WORK/r/m2/ID2.dl"       # ambiguous
expect_exit 0 "$HUMANAV" eval "$WORK/suite.tsv" --responses "$WORK/r" --format json
expect_json "$WORK/out"
if have_python; then
  python3 - "$WORK/out" <<'PY' || fail "hostile replies are not reported as rows"
import json, sys
rows = {(r["model"], r["id"]): r for r in json.load(open(sys.argv[1]))["rows"]}
assert rows[("m1", "ID0")]["status"] == "assessed" and rows[("m1", "ID0")]["before"]["syntax_valid"] is False
assert rows[("m1", "ID1")]["status"] == "too-large", rows[("m1", "ID1")]
assert rows[("m1", "ID2")]["after"]["semantic_correct"] is True
assert rows[("m2", "ID0")]["status"] == "missing"
assert rows[("m2", "ID1")]["status"] == "unreadable", rows[("m2", "ID1")]   # a directory
assert rows[("m2", "ID2")]["status"] == "ambiguous"
PY
fi
# The 50 MB reply is read when the limit allows it; it is a syntax error, not a crash (no time
# limit: on a loaded machine its parse and repair can take longer than the default 60 s).
expect_exit 0 "$HUMANAV" eval "$WORK/suite.tsv" --responses "$WORK/r" --format csv --max-reply-size 64M --time-limit 0
expect_contains "$WORK/out" "ID1,m1,assessed,0,0,"
# A reply that crashes libclingo (SIGFPE on INT_MIN / -1) and one whose grounding does not end:
# rows "crashed" and "timed-out"; the other rows of the same worker pool are still assessed.
# (The endless one runs alone under a short limit, so that no other row depends on the machine's load.)
mkdir -p "$WORK/h/m3" "$WORK/t/m4"
printf 'p(-2147483648). q(-1).\nr(Z) :- p(X), q(Y), Z = X / Y.\n:- not cross_straight(1).\n' >"$WORK/h/m3/ID0.lp"
printf ':- not cross_right(1).\n' >"$WORK/h/m3/ID2.lp"
expect_exit 0 "$HUMANAV" eval "$WORK/suite.tsv" --responses "$WORK/h" --format csv --jobs 2
expect_contains "$WORK/out" "ID0,m3,crashed,"
expect_contains "$WORK/out" "SIGFPE"
expect_contains "$WORK/out" "ID1,m3,missing,"
expect_contains "$WORK/out" "ID2,m3,assessed,1,1,correct,1,1,1,correct,1,0,"
printf 'd(1..5000).\nr(X,Y,Z) :- d(X), d(Y), d(Z).\n:- not cross_left(1).\n' >"$WORK/t/m4/ID1.lp"
expect_exit 0 "$HUMANAV" eval "$WORK/suite.tsv" --responses "$WORK/t" --format csv --time-limit 2
expect_contains "$WORK/out" "ID1,m4,timed-out,"
# --responses that is a file, or absent: exit 2 with the reason.
expect_exit 2 "$HUMANAV" eval "$SUITE" --responses "$SUITE"
expect_contains "$WORK/err" "is not a directory"
expect_exit 2 "$HUMANAV" eval "$SUITE" --responses "$WORK/nowhere"
expect_contains "$WORK/err" "does not exist"
expect_exit 2 "$HUMANAV" eval "$SUITE"
expect_contains "$WORK/err" "give the replies: --responses DIR (recorded) or --llm URL --model NAME"
# A suite with a broken line: every broken line named, nothing evaluated.
printf 'ID0\tturn left\tleft\nthis line has no tab\nID2\tturn right\tsideways\n' >"$WORK/broken.tsv"
expect_exit 2 "$HUMANAV" eval "$WORK/broken.tsv" --responses "$REPLIES"
expect_contains "$WORK/err" "broken.tsv:2: error: expected 'instruction<TAB>expected'"
expect_contains "$WORK/err" "broken.tsv:3: error: the expected sequence 'sideways' is not valid"
expect_contains "$WORK/err" "nothing was evaluated"
expect_empty "$WORK/out"
# A row whose scenario is broken is refused when the suite is read (the scenario's own parser and
# schema), not assessed with the model blamed; so is an id that cannot name a reply file.
printf 'A\tturn left\tleft\t{"step":1,"landmark":"a\\").#script"}\nB\tturn left\tleft\t{"step":\nC\tturn left\tleft\t{"step": 1, "junction": "intersection"} | {"step": 1, "colour": 3}\n' >"$WORK/scen.tsv"
expect_exit 2 "$HUMANAV" eval "$WORK/scen.tsv" --responses "$REPLIES" --format csv
expect_contains "$WORK/err" "scen.tsv:1: error: the scenario is not valid: "
expect_contains "$WORK/err" "[scenario-bad-value]"
expect_contains "$WORK/err" "scen.tsv:2: error: the scenario is not valid: not valid JSON"
expect_contains "$WORK/err" "scen.tsv:3: error: the scenario is not valid: "
expect_contains "$WORK/err" "the suite has 3 broken lines; nothing was evaluated"
expect_empty "$WORK/out"
printf 'a/b\tturn left\tleft\n..\tturn left\tleft\na b\tturn left\tleft\n\xff\tturn left\tleft\n\x1b[31m\tturn left\tleft\t{"step": 1}\n' >"$WORK/ids.tsv"
expect_exit 2 "$HUMANAV" eval "$WORK/ids.tsv" --responses "$REPLIES"
expect_contains "$WORK/err" "ids.tsv:1: error: the id 'a/b' is not valid: it holds a '/'"
expect_contains "$WORK/err" "ids.tsv:2: error: the id '..' is not valid"
expect_contains "$WORK/err" "ids.tsv:3: error: the id 'a b' is not valid: it holds a space"
expect_contains "$WORK/err" "ids.tsv:4: error: the id '\xff' is not valid"
expect_contains "$WORK/err" "ids.tsv:5: error: the id '\x1b[31m' is not valid"
grep -q "expected sequence" "$WORK/err" && fail "an invalid id is blamed on the expected sequence"
grep -q "$(printf '\x1b')" "$WORK/err" && fail "an ESC byte reaches the terminal"
printf '# only a comment\n\n' >"$WORK/empty.tsv"
expect_exit 2 "$HUMANAV" eval "$WORK/empty.tsv" --responses "$REPLIES"
expect_contains "$WORK/err" "the suite is empty: it holds no instruction"
grep -q "broken line" "$WORK/err" && fail "an empty suite is called broken"
printf '\x00\x01binary' >"$WORK/binary.tsv"
expect_exit 2 "$HUMANAV" eval "$WORK/binary.tsv" --responses "$REPLIES"
expect_contains "$WORK/err" "binary"
expect_exit 2 "$HUMANAV" eval "$WORK" --responses "$REPLIES"
expect_exit 2 "$HUMANAV" eval "$SUITE" --responses "$REPLIES" --jobs 0
expect_exit 2 "$HUMANAV" eval "$SUITE" --responses "$WORK/r/m1"   # a model folder: no model directory in it
expect_contains "$WORK/err" "holds no model directory"
# -o over the suite is refused.
cp "$SUITE" "$WORK/s.tsv"
expect_exit 2 "$HUMANAV" eval "$WORK/s.tsv" --responses "$REPLIES" -o "$WORK/s.tsv"
cmp -s "$SUITE" "$WORK/s.tsv" || fail "-o over the suite changed it"
# --help names both sources (asking models: tests/llm/run_llm_tests.py, the eval_* cases).
expect_exit 0 "$HUMANAV" eval --help
expect_contains "$WORK/out" "--responses DIR"
expect_contains "$WORK/out" "--llm URL --model NAME"
expect_contains "$WORK/out" "--save-responses DIR"

finish
