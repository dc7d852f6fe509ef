#!/usr/bin/env python3
"""The "Agreement with POV-Ray 3.7" table of docs/compare.md: `zeroset compare` on every scene in
scenes/ at 160x120 with 2 threads, one Markdown row per scene.

    python3 tests/cross/agreement_table.py build/zeroset > /tmp/agreement.md
    python3 tests/cross/agreement_table.py build/zeroset --doc [docs/compare.md]
    python3 tests/cross/agreement_table.py --from-doc [--doc docs/compare.md]

Without --doc the table is printed. With --doc, it replaces what lies between the agreement-table
markers of docs/compare.md (or of the file given), and its totals (scenes, passes, pixels over each
check's threshold, and how the reference arbitrated them) replace what lies between the
agreement-summary markers of README.md (--summary FILE to change that file). --from-doc runs
nothing: it reads the table back from the doc and writes the totals again.
"""
import argparse
import glob
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tests", "docs"))
from markers import replace_between_markers  # noqa: E402
ROW = re.compile(r"^\s+(beauty|mask|depth|normal)\s+(\S+)\s+(\d+)\s+(\d+)\s+(\S+)"
                 r"\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+)(?:\s+(\d+))?")
CPU = re.compile(r"POV-Ray/zeroset [0-9.]+x wall, ([0-9.]+)x CPU")
HEADER = ["| scene | result | beauty | mask | depth | normal | POV-Ray wrong / zeroset wrong / "
          "within tolerance / unsettled | POV-Ray CPU ÷ zeroset CPU |",
          "|---|---|---|---|---|---|---|---|"]
CHECKS = ("beauty", "mask", "depth", "normal")


def between_markers(path, name):
    with open(path) as f:
        text = f.read()
    begin, end = f"<!-- {name}:begin -->", f"<!-- {name}:end -->"
    if begin not in text or end not in text:
        sys.exit(f"{path}: no {begin} ... {end} markers")
    return text.split(begin, 1)[1].split(end, 1)[0]


def run_compares(zeroset):
    """One row per scene: [name, result, beauty, mask, depth, normal, "pov / zs / tol / unsettled",
    cpu]."""
    rows, failed = [], 0
    for path in sorted(glob.glob(os.path.join(ROOT, "scenes", "*.yaml"))):
        name = os.path.splitext(os.path.basename(path))[0]
        p = subprocess.run([zeroset, "compare", path, "--threads", "2"],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        found = {m.group(1): m for m in map(ROW.match, p.stdout.splitlines()) if m}
        over = [found[k].group(4) if k in found else "-" for k in CHECKS]
        pov = sum(int(m.group(6)) for m in found.values())
        zs = sum(int(m.group(7)) for m in found.values())
        tol = sum(int(m.group(8)) for m in found.values())
        unsettled = sum(int(m.group(10) or 0) for m in found.values())
        cpu = CPU.search(p.stdout)
        result = {0: "pass", 1: "FAIL", 3: "pass (geometry)"}.get(p.returncode, "error")
        failed += p.returncode not in (0, 3)
        rows.append([name, result] + over + [f"{pov} / {zs} / {tol} / {unsettled}", cpu.group(1) if cpu else "-"])
        print("| " + " | ".join(rows[-1]) + " |", file=sys.stderr, flush=True)
    return rows, failed


def rows_from_table(text):
    rows = []
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 8 and cells[0] not in ("scene", "---"):
            rows.append(cells)
    return rows


def summary(rows):
    """The totals the README shows."""
    def total(i):
        return sum(int(r[i]) for r in rows if r[i].isdigit())
    passed = sum(r[1].startswith("pass") for r in rows)
    def part(r, k):  # rows written before the unsettled count have three parts
        parts = r[6].split("/")
        return int(parts[k]) if k < len(parts) else 0
    arb = [sum(part(r, k) for r in rows) for k in range(4)]
    return ("Every scene in `scenes/` compared with POV-Ray 3.7 at 160×120 (compare's default), "
            "2 threads; every pixel over a check's threshold re-traced with the certified "
            "`reference` solver, which says who is wrong (in the beauty image only where a "
            "geometry check confirms POV-Ray's error; the rest is unsettled and counts).\n\n"
            "| scenes | pass | pixels over a check's threshold: beauty, mask, depth, normal "
            "| of those, POV-Ray wrong / zeroset wrong / within tolerance / unsettled |\n"
            "|---|---|---|---|\n"
            f"| {len(rows)} | {passed} | {', '.join(str(total(i)) for i in range(2, 6))} "
            f"| {arb[0]} / {arb[1]} / {arb[2]} / {arb[3]} |\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("zeroset", nargs="?", help="the zeroset executable (build/zeroset)")
    ap.add_argument("--doc", nargs="?", const=os.path.join(ROOT, "docs", "compare.md"),
                    help="write the table between the agreement-table markers of this file "
                         "(default: docs/compare.md) and the totals into --summary")
    ap.add_argument("--summary", default=os.path.join(ROOT, "README.md"),
                    help="the file whose agreement-summary markers get the totals (README.md)")
    ap.add_argument("--from-doc", action="store_true",
                    help="compare nothing: read the table from --doc and write the totals again")
    a = ap.parse_args()
    if a.from_doc:
        a.doc = a.doc or os.path.join(ROOT, "docs", "compare.md")
        rows = rows_from_table(between_markers(a.doc, "agreement-table"))
        if not rows:
            sys.exit(f"{a.doc}: no table rows between the agreement-table markers")
        replace_between_markers(a.summary, "agreement-summary", summary(rows))
        print(summary(rows), end="")
        return 0
    if not a.zeroset:
        ap.error("give the zeroset executable (or --from-doc)")
    rows, failed = run_compares(a.zeroset)
    table = "\n".join(HEADER + ["| " + " | ".join(r) + " |" for r in rows]) + "\n"
    if a.doc:
        replace_between_markers(a.doc, "agreement-table", table)
        replace_between_markers(a.summary, "agreement-summary", summary(rows))
        print(f"agreement table: {len(rows)} rows written to {a.doc}, totals to {a.summary}")
    else:
        print(table, end="")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
