#!/usr/bin/env python3
"""Smoke test of tests/bench/scale.py: every family at N = 1 and 10 and two small image sizes,
one run each, into OUT; checks that the CSV has every row rendered (status ok, some camera ray
hit something), that the tables and plots were written. No timing is asserted.
  scale_smoke.py ZEROSET_EXE OUT_DIR"""

import csv
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
import scale  # noqa: E402

exe, out = sys.argv[1], sys.argv[2]
subprocess.run([sys.executable, os.path.join(here, "scale.py"), "--exe", exe, "--out", out,
                "--quick", "--max-n", "10", "--repeat", "1", "--timeout", "120"], check=True)
with open(os.path.join(out, "scale.csv")) as fh:
    rows = list(csv.DictReader(fh))
want = {("n", fam, n, 320) for fam in scale.FAMILIES for n in (1, 10)}
want |= {("size", fam, 10, w) for fam in scale.FAMILIES for w in (80, 160)}
got = {(r["sweep"], r["family"], int(r["n"]), int(r["width"])) for r in rows}
fail = []
if got != want:
    fail.append(f"rows missing: {sorted(want - got)}, unexpected: {sorted(got - want)}")
for r in rows:
    if r["status"] != "ok":
        fail.append(f"{r['sweep']} {r['family']} N={r['n']} {r['width']}: {r['status']}")
    elif not float(r["hit_fraction"]) > 0:
        fail.append(f"{r['family']} N={r['n']}: no camera ray hit anything")
for name in ("scale.md", "readme.md", "scale_trace.svg", "scale_whole.svg", "scale_rss.svg",
             "scale_size.svg"):
    if not os.path.getsize(os.path.join(out, name)):
        fail.append(f"{name} is empty")
for msg in fail:
    print("FAIL:", msg)
sys.exit(1 if fail else 0)
