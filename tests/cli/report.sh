# `verify --report FILE.html` and `gate --report FILE.html`: one self-contained page (no script, no
# external style, font or image, nothing to fetch), the stages, the diagnostics with their source
# lines, the counterexample and the missing plan drawn beside the intended one; every text escaped
# (a constraints file whose name is markup). Read with python3's HTML parser; shown in headless
# Chromium (Debian's chromium) when it is installed, else that part is skipped, saying so.
. "$(dirname "$0")/lib.sh"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)

expect_exit 1 "$HUMANAV" verify --constraints "$ROOT/examples/paper/ID1-reversed.dl" --expect left,straight,right --report "$WORK/verify.html"
expect_contains "$WORK/out" "verdict: wrong"   # standard output as without --report
expect_exit 0 "$HUMANAV" verify --constraints "$ROOT/examples/paper/ID1.dl" --expect left,straight,right --horizon 3 --report "$WORK/correct.html"
expect_exit 1 "$HUMANAV" gate --constraints "$ROOT/examples/paper/ID1-reversed.dl" --expect left,straight,right --report "$WORK/gate.html"
expect_contains "$WORK/out" "gate: FAILED (1 of 4 stages failed)"
# A file name that is markup, and an error in it with its source line.
hostile="$WORK/<b>Joe's & \"x\" ]]>.lp"
printf ':- not cross_left(1)\n:- not cross_right(2). %% <script>alert(1)</script>\n' > "$hostile"
expect_exit 1 "$HUMANAV" gate --constraints "$hostile" --expect left,right --report "$WORK/parse.html" --format json
expect_json "$WORK/out"
# Constraints that do not parse: the page shows why nothing was verified.
printf ':- not cross_left(1)\n' > "$WORK/broken.lp"
expect_exit 1 "$HUMANAV" verify --constraints "$WORK/broken.lp" --expect left --report "$WORK/broken.html"
expect_contains "$WORK/broken.html" "the inputs could not be loaded"
expect_contains "$WORK/broken.html" "missing-period"
# The report never replaces an input, and a report that cannot be written is an I/O error.
cp "$ROOT/examples/paper/ID1.dl" "$WORK/in.dl"
expect_exit 2 "$HUMANAV" verify --constraints "$WORK/in.dl" --expect left,straight,right --report "$WORK/in.dl"
cmp -s "$WORK/in.dl" "$ROOT/examples/paper/ID1.dl" || fail "--report overwrote its input"
expect_exit 2 "$HUMANAV" gate --constraints "$WORK/in.dl" --expect left,straight,right --report "$WORK/in.dl"
expect_exit 2 "$HUMANAV" verify --constraints "$WORK/in.dl" --expect left,straight,right --report "$WORK/no/such/dir/r.html"
expect_contains "$WORK/err" "cannot write the report"

# eval --report: the tables as a page, the plans of a wrong row on demand; never inside --responses.
expect_exit 0 "$HUMANAV" eval "$ROOT/tests/data/paper-suite.tsv" --responses "$ROOT/tests/data/replies" --report "$WORK/eval.html"
expect_contains "$WORK/out" "| fixture-good |"   # the markdown tables as without --report
cp -r "$ROOT/tests/data/replies" "$WORK/replies"
expect_exit 2 "$HUMANAV" eval "$ROOT/tests/data/paper-suite.tsv" --responses "$WORK/replies" --report "$WORK/replies/fixture-good/r.html"
[ ! -e "$WORK/replies/fixture-good/r.html" ] || fail "eval --report wrote inside --responses"

if have_python; then
  python3 - "$WORK/eval.html" <<'PY' || fail "eval report structure"
import sys
from html.parser import HTMLParser
class Page(HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.tags, self.classes, self.text = [], [], []
    def handle_starttag(self, tag, attrs):
        self.tags.append(tag)
        self.classes.extend((dict(attrs).get("class") or "").split())
    def handle_data(self, data):
        self.text.append(data)
raw = open(sys.argv[1], encoding="utf-8").read()
page = Page()
page.feed(raw)
text = "".join(page.text)
assert "script" not in page.tags and "link" not in page.tags and "img" not in page.tags
assert page.classes.count("eval") == 4 and page.classes.count("summary") == 1
assert page.classes.count("row") == 12, page.classes.count("row")
# The one wrong reply of ID1: as written and after the repairs, three panels each.
assert page.tags.count("details") == 1 and page.tags.count("svg") == 2
assert "ID1: Turn left at the next junction, then go straight, then turn right." in text
assert "missing-period" in text and "missing: no reply file" in text
assert page.classes.count("plan") == 6
PY
  python3 - "$WORK/verify.html" "$WORK/gate.html" "$WORK/parse.html" "$WORK/correct.html" <<'PY' || fail "report structure"
import sys
from html.parser import HTMLParser

class Page(HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.tags, self.classes, self.text, self.stack = [], [], [], []
        self.attrs = []
    def handle_starttag(self, tag, attrs):
        self.tags.append(tag)
        self.attrs.extend(attrs)
        self.classes.extend((dict(attrs).get("class") or "").split())
    def handle_data(self, data):
        self.text.append(data)

def load(path):
    raw = open(path, encoding="utf-8").read()
    page = Page()
    page.feed(raw)
    assert raw.startswith("<!DOCTYPE html>")
    # Self-contained: nothing to run or fetch.
    assert "script" not in page.tags and "link" not in page.tags and "img" not in page.tags and "iframe" not in page.tags
    for name, value in page.attrs:
        assert name not in ("src", "srcset", "href", "onload", "onerror"), (name, value)
        if name == "xmlns":
            assert value == "http://www.w3.org/2000/svg"
    assert raw.count("http") == raw.count("http://www.w3.org/2000/svg") + raw.count('http-equiv="Content-Security-Policy"')
    assert "Content-Security-Policy" in raw and "default-src 'none'" in raw
    return raw, page

raw, page = load(sys.argv[1])
text = "".join(page.text)
assert "humanav verify: FAILED" in text
assert page.classes.count("plan") == 3, page.classes.count("plan")   # intended, counterexample, missing
assert page.classes.count("junction") == 9
assert "intended: the expected sequence over the same junctions" in text
assert "counterexample (admitted, breaks the sequence)" in text and "missing (intended, excluded by the constraints)" in text
assert "1 intersection: right, 2 intersection: straight, 3 intersection: left" in text

raw, page = load(sys.argv[2])
text = "".join(page.text)
assert "humanav gate: FAILED" in text
assert page.classes.count("stage") == 4
assert page.classes.count("plan") == 3
for stage in ("parse", "lint", "consistent", "meaning"):
    assert "Stage " + stage in text, stage

raw, page = load(sys.argv[3])
text = "".join(page.text)
assert "<b>Joe's & \"x\" ]]>.lp:1:" in text, text          # the name as text, not markup
assert "b" not in page.tags[:page.tags.index("h2")]      # nothing from the name became a tag
assert "missing-period" in text and "expected '.'" in text
assert "1 | :- not cross_left(1)" in text                 # the source line
assert "fix-it: insert" in text
assert page.classes.count("skipped") == 3                # lint, consistent, meaning not run
assert "<script>" not in raw

raw, page = load(sys.argv[4])
assert "humanav verify: passed" in "".join(page.text) and page.classes.count("plan") == 0
PY
else
  echo "note: python3 not found; the report structure is not checked"
fi

browser=$(command -v chromium || command -v chromium-browser || true)
if [ -n "$browser" ] && have_python; then
  profile=$(mktemp -d)
  for page in verify gate parse; do
    timeout 120 "$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
      --disable-background-networking --disable-component-update --disable-sync --user-data-dir="$profile" \
      --window-size=1200,1400 --screenshot="$WORK/$page.png" "file://$WORK/$page.html" >"$WORK/chromium.log" 2>&1 \
      || { fail "chromium could not show $page.html"; tail -5 "$WORK/chromium.log"; }
  done
  rm -rf "$profile"
  # The screenshots show the page: mostly white, with text and (verify, gate) the pictures' ink.
  python3 - "$WORK/verify.png" "$WORK/gate.png" "$WORK/parse.png" "$ROOT/tests/data/pictures/png_compare.py" <<'PY' || fail "report screenshots"
import importlib.util, sys
spec = importlib.util.spec_from_file_location("png_compare", sys.argv[4])
png = importlib.util.module_from_spec(spec)
spec.loader.exec_module(png)
for path, low in ((sys.argv[1], 0.03), (sys.argv[2], 0.03), (sys.argv[3], 0.005)):
    width, height, pixels = png.read_png(path)
    assert (width, height) == (1200, 1400), (path, width, height)
    ink = sum(1 for p in pixels if min(p) < 200) / len(pixels)
    dark_blue = sum(1 for (r, g, b) in pixels if b > 100 and r < 60 and g < 60) / len(pixels)   # the car's path
    print(f"{path}: {ink:.2%} ink, {dark_blue:.3%} path")
    assert low <= ink <= 0.5, (path, ink)
    assert (dark_blue > 0.001) == (path != sys.argv[3]), (path, dark_blue)
PY
else
  echo "note: chromium (Debian chromium) or python3 not found; the reports are not shown in a browser"
fi

[ "$FAILURES" -eq 0 ] || { echo "$FAILURES failure(s)"; exit 1; }
echo "report: all passed"
