#!/usr/bin/env python3
# Counts, per diagnostic id, the repair golden cases (tests/golden/repair) that expect it and those
# where `humanav fix` (with the case's humanav-fix-args) leaves no such diagnostic in the repaired
# program. Prints the rows of the "repaired" table in docs/diagnostics/README.md. Run from the root
# after a build: python3 scripts/count-repairs.py
cases = collections.Counter(); repaired = collections.Counter()
for f in sorted(glob.glob('tests/golden/repair/*.md') + glob.glob('tests/golden/repair/*.dl') + glob.glob('tests/golden/repair/*.lp')):
    text = open(f).read()
    ids = set(re.findall(r'expected-(?:error|warning|note)@[+0-9]* *\{\{.*?\}\} *\[([a-z0-9-]+)\]', text))
    m = re.search(r'humanav-fix-args: *(.*?) *(?:-->|\n)', text)
    args = m.group(1).split() if m else []
    out = subprocess.run(['build/humanav', 'fix'] + args + [f], capture_output=True, text=True)
    tmp = '/tmp/repaired' + os.path.splitext(f)[1].replace('.md', '.lp')
    open(tmp, 'w').write(out.stdout)
    chk = subprocess.run(['build/humanav', 'check', '--format', 'json'] + args + [tmp], capture_output=True, text=True)
    left = set(re.findall(r'"id":"([a-z0-9-]+)"', chk.stdout))
    for i in ids:
        if i in ('solver-warning', 'dialect-inferred'): continue
        cases[i] += 1
        if i not in left: repaired[i] += 1
for i in sorted(cases): print(f'| `{i}` | {cases[i]} | {repaired[i]} |')
