#!/usr/bin/env python3
"""Mutation tests of the validation: does `zeroset compare` fail, and name the right check, when
zeroset is wrong in a known way? (tests/mutation/README.md)

    mutants.py ZEROSET WORKDIR            the cases below; exit 1 if any is not caught
    mutants.py ZEROSET WORKDIR --sweep MD  also the smallest error of each kind still caught,
                                          written to MD as a Markdown table

ZEROSET must be built with -DZEROSET_MUTATIONS=ON (core/mutation.h): each case sets
ZEROSET_MUTANT=NAME[:AMOUNT] for one compare.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = os.path.join(HERE, "scenes")

# (ZEROSET_MUTANT, scene, the checks that must fail). compare must exit 1 with each of those
# checks named in its verdict line; other checks may fail too.
CASES = [
    ("hit-distance:1e-4", "spheres.yaml", {"depth"}),
    ("hit-distance:-1e-4", "spheres.yaml", {"depth"}),
    ("blob-component:1", "blob.yaml", {"mask"}),
    ("normal-tilt:180", "spheres.yaml", {"normal"}),
    # Invisible in every image (both renderers shade and draw normals facing the viewer); caught
    # by checking zeroset's outward normal against Inside() (validate/compare.cpp).
    ("normal-flip", "spheres.yaml", {"normal"}),
    ("torus-sheet", "torus.yaml", {"depth", "normal"}),
    ("pixel-column:1", "spheres.yaml", {"depth"}),
    ("grazing-root:0.05", "spheres.yaml", {"depth"}),
    # Shading errors: the reference re-shades with zeroset's own model and agrees with them, so
    # compare must not take its word that POV-Ray is wrong (docs/compare.md, "Arbitration").
    ("highlight:0.2", "layers.pov", {"beauty"}),
    ("layer-order", "layers.pov", {"beauty"}),
    ("import-drop-object", "import.pov", {"mask"}),
    ("import-add-object", "import.pov", {"depth"}),  # in front of the difference
    ("import-drop-transform", "import.pov", {"mask"}),
    ("import-csg-op", "import.pov", {"mask"}),
    ("import-inverse", "import.pov", {"mask"}),
]

# Each scene without a mutant passes (exit 0, or 3 for a .pov whose beauty is not counted):
# every failure above is the mutant's.
# no_image.pov: an object POV-Ray hides from camera rays, which the import models (it used to be
# drawn, and compare caught that as a mask failure).
CONTROLS = ["spheres.yaml", "blob.yaml", "torus.yaml", "import.pov", "no_image.pov", "layers.pov"]

# The sweeps: each mutant at amounts from large to small, stopping after the first one compare
# does not catch. (mutant, scene, amounts, unit)
SWEEPS = [
    ("hit-distance", "spheres.yaml",
     [1e-3, 3e-4, 1e-4, 7e-5, 5e-5, 3e-5, 2e-5, 1e-5, 5e-6], "relative"),
    ("hit-distance", "spheres.yaml",
     [-1e-3, -3e-4, -1e-4, -7e-5, -5e-5, -3e-5, -2e-5, -1e-5, -5e-6], "relative"),
    ("blob-component", "blob.yaml",
     [1, 0.1, 0.01, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6], "of its field"),
    ("normal-tilt", "spheres.yaml",
     [180, 10, 1, 0.5, 0.3, 0.2, 0.15, 0.12, 0.1, 0.08, 0.05], "degrees"),
    ("pixel-column", "spheres.yaml",
     [1, 0.5, 0.2, 0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001], "pixels"),
    ("grazing-root", "spheres.yaml",
     [0.05, 0.02, 0.01, 0.005, 0.002, 0.001, 5e-4, 2e-4, 1e-4, 5e-5], "relative gap"),
]

ROW = re.compile(r"^\s+(beauty|mask|depth|normal|roundtrip)\s+(\S+)\s+(\d+)\s+(\d+)\s+(\S+)"
                 r"\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+)")


class Result:
    def __init__(self, rc, out, seconds):
        self.rc, self.out, self.seconds = rc, out, seconds
        m = re.search(r"^compare [^\n]*: (.*)$", out, re.M)
        self.verdict = m.group(1) if m else "(no verdict line)"
        m = re.match(r"FAIL \(([^)]*)\)", self.verdict)
        self.failed = set(s.strip() for s in m.group(1).split(",")) if m else set()
        # check -> (over, povray wrong, zeroset wrong, within tolerance, readings differ)
        self.rows = {}
        for line in out.splitlines():
            r = ROW.match(line)
            if r:
                self.rows[r.group(1)] = tuple(int(r.group(i)) for i in (4, 6, 7, 8, 9))

    def wrong(self, check):
        """Pixels of `check` counted against zeroset: zeroset wrong plus readings differ."""
        r = self.rows.get(check)
        return r[2] + r[4] if r else 0


def compare(zeroset, workdir, mutant, scene):
    name = (mutant or "none").replace(":", "_") + "-" + os.path.splitext(scene)[0]
    env = dict(os.environ)
    env.pop("ZEROSET_MUTANT", None)
    if mutant:
        env["ZEROSET_MUTANT"] = mutant
    start = time.monotonic()
    p = subprocess.run([zeroset, "compare", os.path.join(SCENES, scene), "--threads", "2",
                        "--report", os.path.join(workdir, name)],
                       env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    res = Result(p.returncode, p.stdout, time.monotonic() - start)
    with open(os.path.join(workdir, name + ".txt"), "w") as f:
        f.write(p.stdout)
    return res


def run_cases(zeroset, workdir):
    failures = []
    for scene in CONTROLS:
        r = compare(zeroset, workdir, "", scene)
        ok = r.rc in (0, 3)
        print(f"{'ok ' if ok else 'BAD'} control {scene}: exit {r.rc}, {r.verdict}", flush=True)
        if not ok:
            failures.append(f"control {scene} does not pass: {r.verdict}\n{r.out}")
    for mutant, scene, checks in CASES:
        r = compare(zeroset, workdir, mutant, scene)
        ok = r.rc == 1 and checks <= r.failed
        print(f"{'ok ' if ok else 'BAD'} {mutant or '(no mutant)'} on {scene}: exit {r.rc}, "
              f"{r.verdict}; expected {', '.join(sorted(checks))} to fail", flush=True)
        if not ok:
            failures.append(f"{mutant} on {scene}: exit {r.rc}, {r.verdict}\n{r.out}")
    return failures


def fmt(x):
    return f"{x:g}"


def sweep(zeroset, workdir, md):
    lines = [
        "# Mutation sweep: the smallest error of each kind `zeroset compare` still catches",
        "",
        "Generated by `python3 tests/mutation/mutants.py ZEROSET /tmp/mutants "
        "--sweep docs/bench/mutation.md`, ZEROSET a build with `-DZEROSET_MUTATIONS=ON` such as "
        "`build-asan/zeroset` (tests/mutation/README.md). Each mutant at decreasing amounts on its scene "
        "(tests/mutation/scenes, 160x120), until compare passes; *caught* is the smallest amount "
        "at which it failed, with the checks that failed and the pixels counted against zeroset "
        "there (zeroset wrong or readings differ); *missed* the next amount, at which it passed.",
        "",
        "| mutant | scene | caught at | failed checks | pixels against zeroset | missed at |",
        "|---|---|---|---|---|---|",
    ]
    for mutant, scene, amounts, unit in SWEEPS:
        caught, missed = None, None
        for a in amounts:
            r = compare(zeroset, workdir, f"{mutant}:{a:g}", scene)
            print(f"  sweep {mutant}:{a:g} on {scene}: {r.verdict}", flush=True)
            if r.rc == 1:
                caught = (a, r)
            else:
                missed = a
                break
        if caught:
            a, r = caught
            where = ", ".join(f"{c} {r.wrong(c)}" for c in ("mask", "depth", "normal")
                              if r.wrong(c))
            lines.append(f"| {mutant} | {scene} | {fmt(a)} {unit} | {', '.join(sorted(r.failed))} "
                         f"| {where or '-'} | {fmt(missed) + ' ' + unit if missed is not None else 'not reached'} |")
        else:
            lines.append(f"| {mutant} | {scene} | not caught at {fmt(amounts[0])} {unit} | - | - | - |")
    for mutant, scene, checks in CASES:
        if not mutant or ":" in mutant:
            continue
        r = compare(zeroset, workdir, mutant, scene)
        where = ", ".join(f"{c} {r.wrong(c)}" for c in ("mask", "depth", "normal") if r.wrong(c))
        state = "caught" if r.rc == 1 else "NOT caught"
        lines.append(f"| {mutant} | {scene} | {state} (no amount) | "
                     f"{', '.join(sorted(r.failed)) or '-'} | {where or '-'} | - |")
    with open(md, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"wrote {md}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("zeroset")
    ap.add_argument("workdir")
    ap.add_argument("--sweep", metavar="MD", help="also sweep the amounts; write the table to MD")
    args = ap.parse_args()
    if not shutil.which("povray"):
        print("povray is not installed (apt-get install povray): skipped")
        return 77
    os.makedirs(args.workdir, exist_ok=True)
    start = time.monotonic()
    failures = run_cases(args.zeroset, args.workdir)
    if args.sweep:
        sweep(args.zeroset, args.workdir, args.sweep)
    print(f"{time.monotonic() - start:.0f} s")
    for f in failures:
        print("\nFAILED: " + f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
