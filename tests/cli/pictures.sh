# Pictures of plans: `plan --format svg`. Structure (junction glyphs, arrows, labels, exits, signs)
# read with python3's XML parser, which also proves the document well-formed; user text (a
# landmark name from a --kb file) escaped; and the picture rendered by rsvg-convert (Debian's
# librsvg2-bin) compared with the reviewed reference PNGs in tests/data/pictures (1 % of the pixels
# may differ: anti-aliasing). Without rsvg-convert or python3 those parts are skipped, saying so.
. "$(dirname "$0")/lib.sh"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
DATA="$ROOT/tests/data/pictures"

expect_exit 0 "$HUMANAV" plan --constraints "$ROOT/examples/paper/ID1.dl" --format svg
cp "$WORK/out" "$WORK/id1.svg"
expect_exit 0 "$HUMANAV" plan --constraints "$DATA/signs-constraints.lp" --scenario "$DATA/signs.lp" --format svg
cp "$WORK/out" "$WORK/signs.svg"
# A landmark whose name is hostile text: a --kb file may hold any string.
cp "$ROOT/kb/handbook.dl" "$WORK/kb.dl"
printf 'landmark(2,"Joe'"'"'s <Bar> & \\"Grill\\" ]]> <script>x</script>").\n' >> "$WORK/kb.dl"
expect_exit 0 "$HUMANAV" plan --kb "$WORK/kb.dl" --constraints "$ROOT/examples/paper/ID1.dl" --format svg
cp "$WORK/out" "$WORK/hostile.svg"
expect_lacks "$WORK/hostile.svg" "<script"
expect_lacks "$WORK/hostile.svg" "<Bar>"
expect_contains "$WORK/hostile.svg" "Joe&#39;s &lt;Bar&gt; &amp;"

# describe --format svg: one panel per reading, free steps labelled "any maneuver".
expect_exit 1 "$HUMANAV" describe --constraints "$ROOT/examples/paper/ID2.dl" --horizon 3 --format svg
cp "$WORK/out" "$WORK/readings.svg"
expect_exit 0 "$HUMANAV" describe --constraints "$ROOT/examples/paper/ID0.dl" --horizon 3 --format svg
cp "$WORK/out" "$WORK/reading.svg"
expect_contains "$WORK/reading.svg" ">any maneuver</text>"
expect_contains "$WORK/reading.svg" "reading 1: straight,right (28 plans; kinds 1 of 8)"

# Pictures of what --explain and --emit-program print are refused.
expect_exit 2 "$HUMANAV" plan --constraints "$ROOT/examples/paper/ID1.dl" --format svg --explain
expect_contains "$WORK/err" "--format svg draws plans; it cannot show --explain"
expect_exit 2 "$HUMANAV" plan --constraints "$ROOT/examples/paper/ID1.dl" --format svg --emit-program
# No plan at all: still a picture (saying so), exit 1 as for text.
printf ':- cross_left(1).\n:- not cross_left(1).\n' > "$WORK/none.lp"
expect_exit 1 "$HUMANAV" plan --constraints "$WORK/none.lp" --format svg
expect_contains "$WORK/out" ">no plan</text>"

if have_python; then
  python3 - "$WORK/id1.svg" "$WORK/signs.svg" "$WORK/hostile.svg" "$WORK/out" "$WORK/readings.svg" "$WORK/reading.svg" <<'PY' || fail "SVG structure"
import sys
import xml.etree.ElementTree as ET
S = "{http://www.w3.org/2000/svg}"
def load(path):
    root = ET.parse(path).getroot()
    assert root.tag == S + "svg" and root.get("version") == "1.1", root.attrib
    assert root.find(S + "title") is not None
    return root
def by_class(root, name):
    return [e for e in root.iter() if name in (e.get("class") or "").split()]
def texts(root):
    return [e.text for e in root.iter(S + "text")]

id1 = load(sys.argv[1])
assert len(by_class(id1, "plan")) == 8
junctions = by_class(id1, "junction")
assert len(junctions) == 24, len(junctions)
assert len(by_class(id1, "roundabout")) == 12 and len(by_class(id1, "intersection")) == 12
assert len(by_class(id1, "exit-number")) == 48          # four per roundabout
paths = by_class(id1, "car-path")
assert len(paths) == 24 and all(p.get("marker-end") for p in paths)  # one arrow per maneuver
t = texts(id1)
for caption in ["Plan %d" % i for i in range(1, 9)]:
    assert any(x and x.startswith(caption) for x in t), caption
assert t.count("left (exit 3)") == 4 and t.count("right (exit 1)") == 4 and t.count("straight (exit 2)") == 4
assert t.count("1 intersection") == 4 and t.count("3 roundabout") == 4
assert "Plan 8  (differs at junctions 1, 2, 3)" in t

signs = load(sys.argv[2])
assert len(by_class(signs, "plan")) == 4
assert len(by_class(signs, "detour")) == 4 and len(by_class(signs, "detour-path")) == 4
assert len(by_class(signs, "no_turn")) == 4 and len(by_class(signs, "closed_exit")) == 4
assert len(by_class(signs, "one_way_against")) == 4 and len(by_class(signs, "blocked")) == 4
assert len(by_class(signs, "landmark")) == 4
assert "gas_station" in texts(signs) and "exit 1 closed" in texts(signs)
# Readable without colour: the detour is dashed, the path solid.
assert all(p.get("stroke-dasharray") == "7,4" for p in by_class(signs, "detour-path"))

readings = load(sys.argv[5])
assert len(by_class(readings, "plan")) == 6
captions = [x for x in texts(readings) if x and x.startswith("reading ")]
assert len(captions) == 6 and "reading 4: straight,straight,right (8 plans; kinds 1 of 8)" in captions, captions
load(sys.argv[6])

hostile = load(sys.argv[3])
names = [e.find(S + "title").text for e in by_class(hostile, "landmark")]
assert names and all(n == '"Joe\'s <Bar> & \\"Grill\\" ]]> <script>x</script>"' for n in names), names
load(sys.argv[4])
PY
else
  echo "note: python3 not found; the SVG structure is not checked"
fi

if command -v rsvg-convert >/dev/null 2>&1 && have_python; then
  for picture in id1 signs; do
    rsvg-convert "$WORK/$picture.svg" -o "$WORK/$picture.png" 2>"$WORK/rsvg-err" || { fail "rsvg-convert $picture.svg"; cat "$WORK/rsvg-err"; continue; }
    [ ! -s "$WORK/rsvg-err" ] || { fail "rsvg-convert warned on $picture.svg"; cat "$WORK/rsvg-err"; }
    python3 "$DATA/png_compare.py" "$WORK/$picture.png" "$DATA/$picture.png" 0.01 || fail "$picture.png differs from tests/data/pictures/$picture.png (new picture: $WORK/$picture.png)"
  done
  rsvg-convert "$WORK/hostile.svg" -o "$WORK/hostile.png" || fail "rsvg-convert hostile.svg"
else
  echo "note: rsvg-convert (Debian librsvg2-bin) or python3 not found; the pictures are not rendered"
fi

[ "$FAILURES" -eq 0 ] || { echo "$FAILURES failure(s)"; exit 1; }
echo "pictures: all passed"
