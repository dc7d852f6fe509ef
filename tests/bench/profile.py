#!/usr/bin/env python3
"""Where zeroset's time goes on the scenes that miss the speed target: a perf profile per scene.

For every scene whose trace-time ratio against POV-Ray is below --target at 1 thread in the race
results (tests/bench/race.py's race.csv), or for the scenes given, zeroset renders it once under
`perf record` (1 thread, the race's size, no antialiasing) and the samples are summed by symbol
and by kind of work: root solving, the ray polynomial and its conditioning, primitive tests, CSG,
the BVH, blob fields, isosurface interval evaluation, shading, image output, and so on. The whole
process is sampled, so start-up, parsing and writing the image are in it (they are not in the
race's trace time) and are listed as their own kinds.

  python3 tests/bench/profile.py [--zeroset build/zeroset] [--race docs/bench/race/race.csv]
                                 [--target 3] [--size 640x480] [--out docs/bench/profile]
                                 [--doc [docs/bench.md]] [SCENE ...]

Needs `perf` (Debian: linux-perf) and a kernel that lets this user sample (perf_event_paranoid).
Writes profile.md and profile.csv to --out; with --doc, also replaces the table between the
profile-table markers of docs/bench.md (or of the file given).
"""
import argparse
import csv
import re
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from race import POV_INCLUDE, POV_SCENES, ROOT, corpus_scenes, replace_between_markers  # noqa: E402

# Kinds of work, first match wins: (name, regex on "dso|symbol").
KINDS = [
    ("image output", r"libz\.|libpng|libOpenEXR|libIex|WritePng|WriteExr|WriteImage|EncodeImage"),
    ("kernel", r"\[kernel|\|\[k\]"),
    ("scene import", r"zs::pov::|Sdl|Yaml|YAML|Lexer|Parse|Import|Validate"),
    ("root solving", r"zs::solver::|RootSolver|NewtonBisect|SolveSegment"),
    ("ray polynomial", r"AlongRay|::Quartic\b|ConditionRay|ClipToBounds|Polynomial::"),
    ("isosurface intervals", r"ExprProgram|Interval|IsoSurface|PowInt|PowReal|zs::operator\*"),
    ("libm (pow, exp, sqrt)", r"libm\.so"),
    ("blob fields", r"Blob|AppendPieces|SegmentFeature|Bernstein|Kernel::"),
    ("CSG and clipping", r"zs::Csg|HitList|Clipped|Bounded|Inverted"),
    ("BVH and bounds", r"Aggregate|Bounds3|HitBox|Bvh"),
    ("transforms", r"Transform::|MulPoint|MulVector"),
    ("primitive tests", r"Sphere|Plane|Box::|Quadric|Torus|Superellipsoid|Ratioquadric|"
                        r"PolySurface|Mesh|Triangle|ObjectShape::(Intersect|AllIntersections|Occluded|Inside)|ObjIntersect|ObjAll|Crossings"),
    ("shading and camera", r"Shade|Surface|GenerateRay|RenderScene|Camera|Material"),
    ("memory (memset, memcpy, malloc)", r"libc\.so.*(mem|malloc|free|_int_)"),
]


def kind_of(dso, sym):
    key = f"{dso}|{sym}"
    for name, rx in KINDS:
        if re.search(rx, key):
            return name
    return "other"


def race_ratios(path):
    out = {}
    if not path.exists():
        return out
    with open(path, newline="") as f:
        for r in list(csv.reader(f))[1:]:
            if r[1] == "1" and r[4] not in ("", "-"):
                out[r[0]] = float(r[4])
    return out


def scene_path(label):
    p = Path(label)
    if p.is_absolute():
        return p
    if (ROOT / p).exists():
        return ROOT / p
    return POV_SCENES / p


def profile_one(zs, scene, skip, w, h, work):
    """perf samples of one 1-thread render, as {(dso, symbol): percent}, and the render time."""
    data = work / "perf.data"
    cmd = [zs, "render", str(scene), "-o", str(work / "out.png"), "--width", str(w), "--height",
           str(h), "--threads", "1", "--aa", "1", "--progress", "none"]
    if scene.suffix == ".pov":
        cmd += ["-L", str(POV_INCLUDE), "-L", str(scene.parent)]
        if skip:
            cmd.append("--skip-unsupported")
    p = subprocess.run(["perf", "record", "-q", "-F", "4000", "-o", str(data), "--"] + cmd,
                       capture_output=True, text=True, timeout=900)
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed under perf ({p.returncode}):\n{p.stderr[-1500:]}")
    m = re.search(r"zeroset: \d+x\d+ in ([0-9.]+) s", p.stderr + p.stdout)
    rep = subprocess.run(["perf", "report", "-i", str(data), "--no-children", "--sort", "dso,sym",
                          "--stdio", "-q", "-t", "|"], capture_output=True, text=True, timeout=300)
    samples = {}
    for line in rep.stdout.splitlines():
        parts = [s.strip() for s in line.split("|")]
        if len(parts) < 3 or not parts[0].endswith("%"):
            continue
        sym = re.sub(r"^\[[.k]\]\s*", "", parts[2])
        if parts[2].startswith("[k]"):
            parts[1] = "[kernel]"
        samples[(parts[1], sym)] = samples.get((parts[1], sym), 0) + float(parts[0].rstrip("%"))
    return samples, float(m.group(1)) if m else None


def short(sym):
    sym = sym.replace("(anonymous namespace)::", "")
    sym = re.sub(r"\(.*", "", sym)  # drop argument lists
    sym = sym.replace("zs::", "")
    sym = re.sub(r"<[^<>]*[A-Za-z_][^<>]*>", "<>", sym)  # type arguments, not degrees
    return sym


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("scenes", nargs="*")
    ap.add_argument("--zeroset", default=str(ROOT / "build/zeroset"))
    ap.add_argument("--race", type=Path, default=ROOT / "docs/bench/race/race.csv")
    ap.add_argument("--target", type=float, default=3.0)
    ap.add_argument("--size", default="640x480")
    ap.add_argument("--out", type=Path, default=ROOT / "docs/bench/profile")
    ap.add_argument("--doc", type=Path, nargs="?", const=ROOT / "docs/bench.md",
                    help="also write the table between the profile-table markers of this file "
                         "(default: docs/bench.md)")
    a = ap.parse_args()
    w, h = map(int, a.size.split("x"))
    ratios = race_ratios(a.race)
    skips = {str(p.relative_to(POV_SCENES)): skip for p, skip in corpus_scenes()}
    labels = a.scenes or sorted((l for l, r in ratios.items() if r < a.target),
                                key=lambda l: ratios[l])
    if not labels:
        sys.exit(f"no scene below {a.target}x in {a.race}, and none given")
    started = time.perf_counter()
    rows, details = [], []
    with tempfile.TemporaryDirectory(prefix="zeroset-profile-") as tmp:
        for label in labels:
            work = Path(tmp) / re.sub(r"[^A-Za-z0-9_.-]", "_", label)
            work.mkdir()
            try:
                samples, secs = profile_one(a.zeroset, scene_path(label), skips.get(label, False),
                                            w, h, work)
            except (RuntimeError, subprocess.TimeoutExpired) as e:
                print(f"{label}: {e}", file=sys.stderr)
                continue
            kinds = defaultdict(float)
            for (dso, sym), pct in samples.items():
                kinds[kind_of(dso, sym)] += pct
            top_kinds = sorted(kinds.items(), key=lambda kv: -kv[1])
            top_syms = sorted(samples.items(), key=lambda kv: -kv[1])[:5]
            ratio = ratios.get(label)
            rows.append([label, f"{ratio:.2f}" if ratio else "-", f"{secs:.3f}" if secs else "-"] +
                        [f"{kinds.get(k, 0):.1f}" for k, _ in KINDS] + [f"{kinds.get('other', 0):.1f}"])
            kinds_text = ", ".join(f"{k} {v:.0f}%" for k, v in top_kinds[:3])
            syms_text = ", ".join(f"`{short(s)}` {p:.0f}%" for (_, s), p in top_syms[:3])
            details.append((label, rows[-1][1], kinds_text, syms_text))
            print(f"{label}: {kinds_text}; {syms_text}", flush=True)
    header = ["scene", "POV-Ray ÷ zeroset trace (1 thread)", "zeroset render (s)"] + \
             [k for k, _ in KINDS] + ["other"]
    a.out.mkdir(parents=True, exist_ok=True)
    with open(a.out / "profile.csv", "w", newline="") as f:
        csv.writer(f).writerows([header] + rows)
    lines = [f"{len(details)} scenes below {a.target:g}× at 1 thread ({a.race.relative_to(ROOT) if a.race.is_relative_to(ROOT) else a.race}), "
             f"each rendered once at {w}×{h} under `perf record` "
             f"(`python3 tests/bench/profile.py`, {time.perf_counter() - started:.0f} s). "
             "Shares are of the whole process's samples; profile.csv has every kind.", "",
             "| scene | POV-Ray ÷ zeroset | where the time goes | hottest functions |",
             "|---|---|---|---|"]
    lines += [f"| {l} | {r} | {k} | {s} |" for l, r, k, s in details]
    table = "\n".join(lines) + "\n"
    (a.out / "profile.md").write_text(table)
    print(table)
    if a.doc:
        replace_between_markers(a.doc, "profile-table", table)


if __name__ == "__main__":
    main()
