#!/usr/bin/env python3
"""What a change costs zeroset, in instructions: two builds render the same scenes under callgrind
(1 thread, no antialiasing), and the counts are compared. Instruction counts do not drift with the
machine's load as times do (±20–30% from run to run on this VM), so they show a few per cent.

  python3 tests/bench/instructions.py --old OLD/zeroset [--new build/zeroset] [--size 320x240]
                                      [--names OLD,NEW] [--doc [docs/bench.md]] [SCENE ...]

Two counts per scene and build: the whole process (callgrind's "Collected") and the trace alone
(RenderScene::Render and what it calls: no parsing, bounding or image output, the race's trace
time). SCENE: native scenes or POV-Ray files; default: the plain scenes below, whose appearance
both builds model the same way. Prints a Markdown table; with --doc, puts it between the
instructions-table markers of docs/bench.md (or of the file given). valgrind must be installed.
"""
import argparse
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "docs"))
from markers import replace_between_markers  # noqa: E402

POV_SCENES = Path("/usr/share/povray-3.7/scenes")
POV_INCLUDE = Path("/usr/share/povray-3.7/include")
DEFAULT = [ROOT / "scenes" / f"{s}.yaml" for s in
           ("tori", "csg", "meshes", "showcase", "quadrics", "sphere_plane", "orthographic",
            "superellipsoids", "metaballs_molecule")] + \
          [POV_SCENES / "objects" / f"{s}.pov" for s in ("torus1", "blob1a")] + \
          [POV_SCENES / "objects" / "quartic" / f"{s}.pov" for s in
           ("steiner", "hyptorus", "quarcyl", "bicube", "partorus", "grafbic")]
COLLECTED = re.compile(r"Collected : (\d+)")
RENDER = re.compile(r"^\s*([\d,]+) .*zs::RenderScene::Render\(zs::RenderOptions const&\) const \[",
                    re.M)


def count(zeroset, scene, w, h, work):
    """(process, trace) instructions of one render, or None where the build cannot render it."""
    out = work / "cg.out"
    cmd = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", str(zeroset), "render",
           str(scene), "-o", str(work / "x.png"), "--width", str(w), "--height", str(h),
           "--threads", "1", "--aa", "1", "--progress", "none"]
    if scene.suffix == ".pov":
        cmd += ["-L", str(POV_INCLUDE)]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=1800)
    m = COLLECTED.search(p.stderr)
    if p.returncode != 0 or not m:
        return None
    a = subprocess.run(["callgrind_annotate", "--inclusive=yes", str(out)], capture_output=True,
                       text=True).stdout
    r = RENDER.search(a)
    return int(m.group(1)), int(r.group(1).replace(",", "")) if r else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--old", required=True, help="the zeroset build to compare against")
    ap.add_argument("--new", default=str(ROOT / "build" / "zeroset"))
    ap.add_argument("--size", default="320x240")
    ap.add_argument("--names", default="old,new", help="what the two builds are, for the table")
    ap.add_argument("--doc", nargs="?", const=str(ROOT / "docs" / "bench.md"))
    ap.add_argument("scenes", nargs="*", type=Path)
    args = ap.parse_args()
    w, h = map(int, args.size.split("x"))
    scenes = args.scenes or DEFAULT
    old_rev, new_rev = args.names.split(",")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for scene in scenes:
            old, new = count(args.old, scene, w, h, work), count(args.new, scene, w, h, work)
            name = scene.relative_to(POV_SCENES) if scene.is_relative_to(POV_SCENES) else \
                scene.relative_to(ROOT) if scene.is_relative_to(ROOT) else scene
            if not old or not new:
                rows.append(f"| `{name}` | {'fails' if not old else '-'} | "
                            f"{'fails' if not new else '-'} | | | | |")
                continue
            ratio = lambda a, b: f"{b / a:.3f}" if a and b else "-"  # noqa: E731
            m = lambda v: f"{v / 1e6:.1f}" if v else "-"  # noqa: E731
            rows.append(f"| `{name}` | {m(old[0])} | {m(new[0])} | {ratio(old[0], new[0])} | "
                        f"{m(old[1])} | {m(new[1])} | {ratio(old[1], new[1])} |")
            print(rows[-1], file=sys.stderr)
    table = (f"Instructions (millions) at {w}×{h}, 1 thread, no antialiasing "
             f"(`python3 tests/bench/instructions.py --old OLD/zeroset`); old: {old_rev}, "
             f"new: {new_rev}.\n\n"
             "| scene | process, old | process, new | new ÷ old | trace, old | trace, new | "
             "new ÷ old |\n|---|---|---|---|---|---|---|\n" + "\n".join(rows) + "\n")
    print(table)
    if args.doc:
        replace_between_markers(args.doc, "instructions-table", table)


if __name__ == "__main__":
    main()
