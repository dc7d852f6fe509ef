#!/usr/bin/env python3
"""zeroset against POV-Ray 3.7, scene by scene: trace time and whole-process time.

Every scene is rendered by both programs at the same size, without antialiasing, at each thread
count; the median of --runs runs is kept. Trace time is what each program reports for tracing
alone (zeroset: "WxH in S s"; POV-Ray: "Trace Time ... (S seconds)"), so parsing and bounding are
left out of it on both sides; process time is the wall time of the whole command.

  python3 tests/bench/race.py [--zeroset build/zeroset] [--size 640x480] [--threads 1,2] [--from-csv]
                              [--runs 3] [--out DIR] [--doc [docs/bench.md]] [--summary README.md]
                              [SCENE ...]

SCENE: native scenes (.yaml, exported to .pov for POV-Ray with `zeroset export`) or POV-Ray files
(rendered from the original by both); default: every scene in scenes/ and every POV-Ray sample
scene the importer reads (tests/corpus/expected.txt, "pass", "beauty" and "skip"). Writes race.md
and race.csv to --out; with --doc, also replaces the table between the race-table markers of
docs/bench.md (or of the file given) and its totals per thread count (median, slowest, scenes at
the target) between the race-summary markers of README.md (or of --summary). Run it on an otherwise
idle machine.
"""
import argparse
import csv
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "docs"))
from markers import replace_between_markers  # noqa: E402
POV_SCENES = Path("/usr/share/povray-3.7/scenes").resolve()
POV_INCLUDE = Path("/usr/share/povray-3.7/include")
# Animated scenes render one frame here; they are listed like the others.
ZS_TIME = re.compile(r"zeroset: \d+x\d+ in ([0-9.]+) s")
POV_TIME = re.compile(r"Trace Time:.*\(([0-9.]+) seconds\)")


def corpus_scenes():
    out = []
    for line in (ROOT / "tests/corpus/expected.txt").read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        path, status = line.split("\t")[:2]
        if status in ("pass", "beauty", "skip"):
            out.append((POV_SCENES / path, status == "skip"))
    return out


def timed(cmd, cwd=None, timeout=600):
    start = time.perf_counter()
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    wall = time.perf_counter() - start
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, cmd))} failed ({p.returncode}):\n{p.stderr[-2000:]}")
    return wall, p.stdout + p.stderr


def race_one(zs, scene, skip_unsupported, w, h, threads, runs, work):
    """Median trace and process seconds of both renderers on one scene at one thread count."""
    name = scene.stem
    native = scene.suffix in (".yaml", ".yml", ".json")
    zs_cmd = [zs, "render", str(scene), "-o", str(work / f"{name}.zs.png"), "--width", str(w),
              "--height", str(h), "--threads", str(threads), "--aa", "1", "--progress", "none"]
    pov_dir = scene.parent
    if native:
        pov_file = work / f"{name}.pov"
        if not pov_file.exists():
            timed([zs, "export", str(scene), "-o", str(pov_file), "--width", str(w), "--height",
                   str(h)])
        pov_dir = work
    else:
        pov_file = scene
        zs_cmd += ["-L", str(POV_INCLUDE)]
        if skip_unsupported:
            zs_cmd.append("--skip-unsupported")
    pov_cmd = ["povray", f"+I{pov_file}", f"+O{work / (name + '.pov.png')}", f"+W{w}", f"+H{h}",
               "-A", f"+WT{threads}", "-D", "-P", "-X", "-V", f"+L{pov_dir}", f"+L{POV_INCLUDE}"]
    zt, zp, pt, pp = [], [], [], []
    for _ in range(runs):
        wall, log = timed(zs_cmd)
        m = ZS_TIME.search(log)
        if not m:
            raise RuntimeError(f"no render time in zeroset's output:\n{log[-1000:]}")
        zt.append(float(m.group(1)))
        zp.append(wall)
        wall, log = timed(pov_cmd, cwd=work)
        m = POV_TIME.search(log)
        if not m:
            raise RuntimeError(f"no trace time in POV-Ray's output:\n{log[-1000:]}")
        pt.append(float(m.group(1)))
        pp.append(wall)
    med = statistics.median
    return med(zt), med(pt), med(zp), med(pp)


def fmt_ratio(a, b):
    return f"{a / b:.2f}" if b > 0 else "-"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("scenes", nargs="*", type=Path)
    ap.add_argument("--zeroset", default=str(ROOT / "build/zeroset"))
    ap.add_argument("--size", default="640x480")
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--out", type=Path, default=ROOT / "docs/bench/race")
    ap.add_argument("--doc", type=Path, nargs="?", const=ROOT / "docs/bench.md",
                    help="also write the table between the race-table markers of this file "
                         "(default: docs/bench.md) and its totals into --summary")
    ap.add_argument("--summary", type=Path, default=ROOT / "README.md",
                    help="with --doc: the file whose race-summary markers get the totals")
    ap.add_argument("--from-csv", action="store_true",
                    help="rebuild race.md (and --doc, --summary) from --out's race.csv without "
                         "rendering")
    a = ap.parse_args()
    w, h = map(int, a.size.split("x"))
    threads = [int(t) for t in a.threads.split(",")]
    if a.scenes:
        scenes = [(s.resolve(), False) for s in a.scenes]
    else:
        scenes = [(s, False) for s in sorted((ROOT / "scenes").glob("*.yaml"))] + corpus_scenes()
    a.out.mkdir(parents=True, exist_ok=True)
    rows = []
    started = time.perf_counter()
    if a.from_csv:
        with open(a.out / "race.csv", newline="") as f:
            rows = [[r[0], int(r[1])] + r[2:] for r in list(csv.reader(f))[1:]]
        scenes = sorted({r[0] for r in rows})
        threads = sorted({r[1] for r in rows})
        old = (a.out / "race.md").read_text().split("\n", 1)[0] if (a.out / "race.md").exists() else ""
        m = re.search(r"\(`python3 tests/bench/race.py`, (\d+) s\)", old)
        started -= float(m.group(1)) if m else 0
    with tempfile.TemporaryDirectory(prefix="zeroset-race-") as tmp:
        for scene, skip in ([] if a.from_csv else scenes):
            label = (str(scene.relative_to(POV_SCENES)) if scene.is_relative_to(POV_SCENES)
                     else str(scene.relative_to(ROOT)) if scene.is_relative_to(ROOT) else str(scene))
            work = Path(tmp) / re.sub(r"[^A-Za-z0-9_.-]", "_", label)
            work.mkdir()
            for t in threads:
                try:
                    zt, pt, zp, pp = race_one(a.zeroset, scene, skip, w, h, t, a.runs, work)
                except (RuntimeError, subprocess.TimeoutExpired) as e:
                    print(f"{label}: {e}", file=sys.stderr)
                    rows.append([label, t, "", "", "", "", "", ""])
                    continue
                rows.append([label, t, f"{zt:.3f}", f"{pt:.3f}", fmt_ratio(pt, zt), f"{zp:.3f}",
                             f"{pp:.3f}", fmt_ratio(pp, zp)])
                print(" | ".join(map(str, rows[-1])), flush=True)
    header = ["scene", "threads", "zeroset trace (s)", "POV-Ray trace (s)",
              "POV-Ray ÷ zeroset trace", "zeroset process (s)", "povray process (s)",
              "povray ÷ zeroset process"]
    if not a.from_csv:
        with open(a.out / "race.csv", "w", newline="") as f:
            csv.writer(f).writerows([header] + rows)

    def stats(t, col):
        """(median, min, at the target, scenes) of one ratio column at t threads, or None."""
        ratios = [float(r[col]) for r in rows if r[1] == t and r[col] not in ("", "-")]
        if not ratios:
            return None
        met = sum(x >= (3 if col == 4 else 2) for x in ratios)
        return statistics.median(ratios), min(ratios), met, len(ratios)

    def summary(t, col):
        s = stats(t, col)
        if not s:
            return "-"
        return f"median {s[0]:.2f}×, min {s[1]:.2f}×, {s[2]} of {s[3]} at the target"

    lines = [f"{len(scenes)} scenes at {w}×{h}, no antialiasing, median of {a.runs} runs "
             f"(`python3 tests/bench/race.py`, {time.perf_counter() - started:.0f} s). "
             "Targets: trace ≥ 3×, process ≥ 2×.", ""]
    for t in threads:
        lines.append(f"- {t} thread{'s' if t > 1 else ''}: trace {summary(t, 4)}; "
                     f"process {summary(t, 7)}")
    lines += ["", "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(map(str, r)) + " |" for r in rows]
    table = "\n".join(lines) + "\n"
    (a.out / "race.md").write_text(table)
    print(table)
    if a.doc:
        replace_between_markers(a.doc, "race-table", table)
        # The README's totals: POV-Ray's time over zeroset's, per thread count.
        head = [f"POV-Ray's time ÷ zeroset's on {len(scenes)} scenes at {w}×{h}, no antialiasing, "
                f"median of {a.runs} runs. Trace: each program's own trace time; process: the "
                "whole command.", "",
                "| threads | trace: median | trace: slowest | trace ≥ 3× | process: median "
                "| process: slowest | process ≥ 2× |",
                "|---|---|---|---|---|---|---|"]
        for t in threads:
            cells = [str(t)]
            for col in (4, 7):
                s = stats(t, col)
                cells += [f"{s[0]:.2f}×", f"{s[1]:.2f}×", f"{s[2]} of {s[3]}"] if s else ["-"] * 3
            head.append("| " + " | ".join(cells) + " |")
        replace_between_markers(a.summary, "race-summary", "\n".join(head) + "\n")


if __name__ == "__main__":
    main()
