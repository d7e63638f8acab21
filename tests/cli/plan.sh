# `humanav plan` flag conflicts, and one-value flags given twice in every planner command: a usage
# error (exit 2) that names the conflict, never a silent UNSAT or a silently dropped value.
. "$(dirname "$0")/lib.sh"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
ID1="$ROOT/examples/paper/ID1.dl"

# --instruction replaces --constraints: both at once is refused (it printed UNSATISFIABLE).
expect_exit 2 "$HUMANAV" plan --instruction 'turn left' --constraints "$ID1"
expect_contains "$WORK/err" "--constraints and --instruction exclude each other"
expect_empty "$WORK/out"
expect_exit 0 "$HUMANAV" plan --instruction 'turn left'
expect_contains "$WORK/out" "left"

# A horizon shorter than the instruction's junctions leaves no plan: say why.
expect_exit 2 "$HUMANAV" plan --instruction 'turn left, then turn right' --horizon 1
expect_contains "$WORK/err" "the instruction needs 2 junctions but --horizon is 1"
expect_exit 0 "$HUMANAV" plan --instruction 'turn left, then turn right' --horizon 2
expect_exit 0 "$HUMANAV" plan --instruction 'turn left, then turn right' --horizon 3

# A one-value flag given twice, in every command that takes it; the same flag through its alias too.
expect_exit 2 "$HUMANAV" plan --instruction 'turn left' --instruction 'turn right'
expect_contains "$WORK/err" "flag '--instruction' is given twice"
expect_empty "$WORK/out"
expect_exit 2 "$HUMANAV" plan --constraints "$ID1" --horizon 3 --horizon=4
expect_contains "$WORK/err" "flag '--horizon' is given twice"
expect_exit 2 "$HUMANAV" plan --constraints "$ID1" -n 1 --models 2
expect_contains "$WORK/err" "is given twice"
expect_exit 2 "$HUMANAV" verify --constraints "$ID1" --expect left,straight,right --expect right
expect_contains "$WORK/err" "flag '--expect' is given twice"
expect_exit 2 "$HUMANAV" verify --constraints "$ID1" --instruction 'turn left' --instruction 'turn right'
expect_contains "$WORK/err" "flag '--instruction' is given twice"
expect_exit 2 "$HUMANAV" gate --constraints "$ID1" --instruction 'turn left' --instruction 'turn right'
expect_contains "$WORK/err" "flag '--instruction' is given twice"
expect_exit 2 "$HUMANAV" translate --to dlv --to clingo 'turn left'
expect_contains "$WORK/err" "flag '--to' is given twice"
expect_exit 2 "$HUMANAV" check --format json --format text "$ID1"
expect_contains "$WORK/err" "flag '--format' is given twice"

# Repeatable flags still collect every value.
printf ':- not cross_left(1).\n' > "$WORK/left.lp"
printf ':- cross_right(2).\n' > "$WORK/noright.lp"
expect_exit 0 "$HUMANAV" plan --horizon 2 --constraints "$WORK/left.lp" --constraints "$WORK/noright.lp"
expect_exit 0 "$HUMANAV" check --no-warn=singleton-variable --no-warn=undefined-predicate "$WORK/left.lp"

finish
