# SARIF 2.1.0 from `check --format sarif` and `gate --format sarif`: the structure, the columns in
# Unicode code points, fix-its as `fixes`, and validation by Microsoft's SARIF multitool when it is
# installed (.ci/run installs it with npm into ~/.cache/humanav/npm; HUMANAV_SARIF_MULTITOOL names
# another copy). Without it the validation is skipped with a message.
. "$(dirname "$0")/lib.sh"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)

# A line with a multi-byte character before the error: code points differ from bytes.
printf '%% \xc3\xa9t\xc3\xa9\nnext(Y) :- step(X), Y is X + 1. %% \xc3\xa9\nstep(1).\n' > "$WORK/prolog.lp"
printf 'p("\xc3\xa9") :- q(X), Y is X + 1.\nq(1).\n' > "$WORK/utf8.lp"
expect_exit 1 "$HUMANAV" check --format sarif "$WORK/prolog.lp" "$WORK/utf8.lp"
cp "$WORK/out" "$WORK/check.sarif"
expect_json "$WORK/check.sarif"
(cd "$ROOT" && "$HUMANAV" check --format sarif tests/golden/reply/missing-period.md > "$WORK/reply.sarif")
expect_exit 1 "$HUMANAV" gate --format sarif --constraints "$ROOT/examples/paper/ID0-contradiction.dl" --expect straight,right
cp "$WORK/out" "$WORK/gate.sarif"
expect_json "$WORK/gate.sarif"

if have_python; then
  python3 - "$WORK/check.sarif" "$WORK/reply.sarif" "$WORK/gate.sarif" <<'PY' || fail "SARIF structure"
import json, sys
check, reply, gate = (json.load(open(p)) for p in sys.argv[1:4])
for doc in (check, reply, gate):
    assert doc["version"] == "2.1.0" and len(doc["runs"]) == 1
    run = doc["runs"][0]
    driver = run["tool"]["driver"]
    assert driver["name"] == "humanav" and driver["version"]
    assert run["columnKind"] == "unicodeCodePoints"
    ids = [r["id"] for r in driver["rules"]]
    assert len(ids) == len(set(ids))
    text = json.dumps(doc)
    assert "http" not in text, "no host names in the log"
    for r in driver["rules"]:
        assert r["help"]["text"].endswith("docs/diagnostics/%s.md" % r["id"]), r
    for res in run["results"]:
        assert ids[res["ruleIndex"]] == res["ruleId"]
        assert res["level"] in ("error", "warning", "note")
results = check["runs"][0]["results"]
prolog = [r for r in results if r["ruleId"] == "prolog-syntax"]
assert len(prolog) == 2, results
by_file = {r["locations"][0]["physicalLocation"]["artifactLocation"]["uri"].split("/")[-1]: r for r in prolog}
# 'next(Y) :- step(X), Y is X + 1.': 'is' at byte and code-point column 23 (the line is ASCII before it).
region = by_file["prolog.lp"]["locations"][0]["physicalLocation"]["region"]
assert (region["startLine"], region["startColumn"], region["endColumn"]) == (2, 23, 25), region
# 'p("é") :- q(X), Y is X + 1.': 'is' is at byte column 20 but code point 19.
region = by_file["utf8.lp"]["locations"][0]["physicalLocation"]["region"]
assert (region["startLine"], region["startColumn"], region["endColumn"]) == (1, 19, 21), region
fix = by_file["utf8.lp"]["fixes"][0]["artifactChanges"][0]["replacements"][0]
assert fix["insertedContent"]["text"] == "=" and fix["deletedRegion"]["startColumn"] == 19, fix
# A reply: the location is the reply's own line 5, the fix-it inserts '.' after 'cross_straight(2)'.
res = reply["runs"][0]["results"][0]
assert res["ruleId"] == "missing-period"
loc = res["locations"][0]["physicalLocation"]
assert loc["artifactLocation"]["uri"] == "tests/golden/reply/missing-period.md"
assert loc["artifactLocation"]["uriBaseId"] == "%SRCROOT%"
assert loc["region"]["startLine"] == 5
rep = res["fixes"][0]["artifactChanges"][0]["replacements"][0]
assert rep["deletedRegion"]["startLine"] == 5 and rep["deletedRegion"]["startColumn"] == 18 and rep["deletedRegion"]["endColumn"] == 18
assert rep["insertedContent"]["text"] == "."
# The gate's stages ride along in the run's property bag.
props = gate["runs"][0]["properties"]
assert props["passed"] is False and [s["name"] for s in props["stages"]][0] == "parse"
assert any(r["ruleId"] == "contradiction" for r in gate["runs"][0]["results"])
PY
fi

# gate --format sarif writes one complete log to standard output whatever stopped it: an input
# that cannot be read (exit 2), a usage error after the flags were read (exit 2), an instruction it
# cannot read (exit 1). Only a flag the parser does not know stays plain text (exit 2, no log).
expect_exit 2 "$HUMANAV" gate --format sarif --constraints "$WORK/nonexist.dl"
cp "$WORK/out" "$WORK/gate-io.sarif"
expect_exit 2 "$HUMANAV" gate --format sarif --constraints "$ROOT/examples/paper/ID1.dl" --expect sideways
cp "$WORK/out" "$WORK/gate-usage.sarif"
expect_contains "$WORK/err" "humanav gate: --expect"
expect_exit 1 "$HUMANAV" gate --format sarif --constraints "$ROOT/examples/paper/ID1.dl" --instruction 'turn lfet'
cp "$WORK/out" "$WORK/gate-instruction.sarif"
expect_exit 2 "$HUMANAV" gate --format sarif --constraints "$ROOT/examples/paper/ID1.dl" --scenario "$WORK/nonexist.jsonl"
cp "$WORK/out" "$WORK/gate-scenario.sarif"
expect_exit 2 "$HUMANAV" gate --format sarif --constraints "$ROOT/examples/paper/ID1.dl" --no-such-flag
expect_empty "$WORK/out"
expect_contains "$WORK/err" "unknown flag '--no-such-flag'"
if have_python; then
  python3 - "$WORK" <<'PY' || fail "gate SARIF on a usage, I/O or instruction error"
import json, sys
work = sys.argv[1]
def load(name):
    doc = json.load(open(f"{work}/{name}.sarif"))
    assert doc["version"] == "2.1.0" and len(doc["runs"]) == 1, name
    run = doc["runs"][0]
    assert run["tool"]["driver"]["name"] == "humanav", name
    assert len(run["invocations"]) == 1, name
    props = run["properties"]
    assert props["passed"] is False and isinstance(props["stages"], list), (name, props)
    return run, run["invocations"][0], props
run, inv, props = load("gate-io")
assert inv["exitCode"] == 2 and inv["executionSuccessful"] is False, inv
assert any("cannot read" in n["message"]["text"] for n in inv["toolExecutionNotifications"]), inv
assert any(r["ruleId"] == "io-error" for r in run["results"]), run["results"]
assert props["stages"] == [] and props["exitCode"] == 2, props
run, inv, props = load("gate-usage")
assert inv["exitCode"] == 2 and inv["executionSuccessful"] is False, inv
assert [n["level"] for n in inv["toolExecutionNotifications"]] == ["error"], inv
assert inv["toolExecutionNotifications"][0]["message"]["text"].startswith("--expect: "), inv
run, inv, props = load("gate-instruction")
assert inv["exitCode"] == 1 and inv["executionSuccessful"] is True, inv
assert "toolExecutionNotifications" not in inv, inv
assert any(r["ruleId"] == "instruction-syntax" for r in run["results"]), run["results"]
run, inv, props = load("gate-scenario")
assert inv["exitCode"] == 2 and inv["toolExecutionNotifications"], inv
gate = json.load(open(f"{work}/gate.sarif"))["runs"][0]
assert gate["invocations"][0] == {"executionSuccessful": True, "exitCode": 1}, gate["invocations"]
PY
fi

TOOL=${HUMANAV_SARIF_MULTITOOL:-$HOME/.cache/humanav/npm/node_modules/.bin/sarif-multitool}
if [ -x "$TOOL" ]; then
  for log in check reply gate gate-io gate-usage gate-instruction gate-scenario; do
    "$TOOL" validate "$WORK/$log.sarif" -o "$WORK/$log.validation.sarif" > "$WORK/$log.validation" 2>&1
    rc=$?
    if [ $rc -ne 0 ] || grep -E ': error ' "$WORK/$log.validation" >/dev/null; then
      fail "the SARIF multitool rejects $log.sarif (exit $rc)"
      sed 's/^/  | /' "$WORK/$log.validation" | head -30
    fi
  done
else
  echo "SKIP: the SARIF multitool is not installed (npm install --prefix ~/.cache/humanav/npm @microsoft/sarif-multitool); validation not run"
fi

finish
