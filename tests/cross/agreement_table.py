#!/usr/bin/env python3
"""The README's "Agreement with POV-Ray 3.7" table: `zeroset compare` on every scene in scenes/
at 160x120 with 2 threads, one Markdown row per scene.

    python3 tests/cross/agreement_table.py build/zeroset > /tmp/agreement.md
"""
import glob
import os
import re
import subprocess
import sys

ROW = re.compile(r"^\s+(beauty|mask|depth|normal)\s+(\S+)\s+(\d+)\s+(\d+)\s+(\S+)"
                 r"\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+)")
CPU = re.compile(r"POV-Ray/zeroset [0-9.]+x wall, ([0-9.]+)x CPU")


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    zeroset = sys.argv[1]
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    print("| scene | result | beauty | mask | depth | normal | POV-Ray wrong / zeroset wrong / "
          "within tolerance | POV-Ray CPU ÷ zeroset CPU |")
    print("|---|---|---|---|---|---|---|---|")
    failed = 0
    for path in sorted(glob.glob(os.path.join(root, "scenes", "*.yaml"))):
        name = os.path.splitext(os.path.basename(path))[0]
        p = subprocess.run([zeroset, "compare", path, "--threads", "2"],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        rows = {m.group(1): m for m in map(ROW.match, p.stdout.splitlines()) if m}
        over = {k: rows[k].group(4) if k in rows else "-" for k in ("beauty", "mask", "depth", "normal")}
        pov = sum(int(m.group(6)) for m in rows.values())
        zs = sum(int(m.group(7)) for m in rows.values())
        tol = sum(int(m.group(8)) for m in rows.values())
        cpu = CPU.search(p.stdout)
        result = {0: "pass", 1: "FAIL", 3: "pass (geometry)"}.get(p.returncode, "error")
        failed += p.returncode not in (0, 3)
        print(f"| {name} | {result} | {over['beauty']} | {over['mask']} | {over['depth']} | "
              f"{over['normal']} | {pov} / {zs} / {tol} | {cpu.group(1) if cpu else '-'} |",
              flush=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
