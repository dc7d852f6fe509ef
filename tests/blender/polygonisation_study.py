#!/usr/bin/env python3
"""Blender's polygonisation against the exact surface: renders the study scene with zeroset (the
add-on's ZEROSET engine, exact) and with Cycles and Workbench on Blender's polygonisation at several
render_resolution values (tests/blender/polygonisation_render.py), compares them with
`zeroset compare-blender`, and writes docs/blender/polygonisation.{md,svg,json} and the table
between the `<!-- blender-poly:begin -->` / `<!-- blender-poly:end -->` markers of docs/blender.md
(or of the file given with --doc).

Run from the repository root with a built tree:
  python3 tests/blender/polygonisation_study.py [--build build] [--size 200 150]
      [--resolutions 0.4,0.2,0.1,0.05,0.025] [--work DIR] [--doc docs/blender.md] [--no-doc]
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default="build", help="the build folder holding `zeroset`")
    ap.add_argument("--size", nargs=2, type=int, default=[200, 150], metavar=("W", "H"))
    ap.add_argument("--resolutions", default="0.4,0.2,0.1,0.05,0.025")
    ap.add_argument("--work", help="keep the images here (default: a temporary folder)")
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "blender"))
    ap.add_argument("--doc", default=os.path.join(ROOT, "docs", "blender.md"),
                    help="the Markdown file whose blender-poly markers get the table "
                         "(default: docs/blender.md)")
    ap.add_argument("--no-doc", action="store_true", help="leave --doc alone")
    a = ap.parse_args()
    a.out = os.path.abspath(a.out)

    zeroset = os.path.abspath(os.path.join(a.build, "zeroset"))
    blender = shutil.which("blender")
    if not os.access(zeroset, os.X_OK):
        sys.exit(f"no zeroset executable at {zeroset} (build first, or give --build)")
    if not blender:
        sys.exit("blender is not installed")
    work = a.work or tempfile.mkdtemp(prefix="zeroset-poly-")
    os.makedirs(work, exist_ok=True)
    env = dict(os.environ, PATH=os.path.dirname(zeroset) + os.pathsep + os.environ["PATH"])
    t0 = time.perf_counter()

    # 1. Blender: the exact render through the add-on, Cycles and Workbench per resolution.
    cmd = [blender, "-b", "--factory-startup", "--python-exit-code", "1", "--python",
           os.path.join(ROOT, "tests", "blender", "polygonisation_render.py"), "--", work,
           "--size", str(a.size[0]), str(a.size[1]), "--resolutions", a.resolutions]
    r = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"Blender failed ({r.returncode}):\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}")
    t_blender = time.perf_counter() - t0
    with open(os.path.join(work, "blender.json")) as f:
        blender_report = json.load(f)

    # 2. One comparison run over every image.
    os.makedirs(a.out, exist_ok=True)
    # Run in the work folder, so the JSON names the images without a temporary path.
    cmd = [zeroset, "compare-blender", "--scene", "scene.json", "--exact", "zeroset.exr",
           "--json", os.path.join(a.out, "polygonisation.json"),
           "--markdown", os.path.join(work, "table.md"),
           "--svg", os.path.join(a.out, "polygonisation.svg")]
    for row in blender_report["resolutions"]:
        res = row["render_resolution"]
        for renderer in ("cycles", "workbench"):
            cmd += ["--other", f"{renderer}-{res:g}.exr", "--label", renderer,
                    "--resolution", f"{res:g}", "--vertices", str(row["vertices"])]
    t1 = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=work)
    t_compare = time.perf_counter() - t1
    if r.returncode == 2:
        sys.exit(f"zeroset compare-blender failed:\n{r.stdout}\n{r.stderr}")
    sys.stdout.write(r.stdout)
    claim = "holds" if r.returncode == 0 else "FAILS"
    total = time.perf_counter() - t0

    with open(os.path.join(work, "table.md")) as f:
        table = f.read()
    command = "python3 tests/blender/polygonisation_study.py --build build"
    if a.size != [200, 150]:
        command += f" --size {a.size[0]} {a.size[1]}"
    if a.resolutions != "0.4,0.2,0.1,0.05,0.025":
        command += f" --resolutions {a.resolutions}"
    w, h = blender_report["width"], blender_report["height"]
    notes = (f"{w}x{h}, one sample through each pixel centre (Cycles: 1 sample, box filter 0.01 px; "
             f"Workbench: anti-aliasing off; zeroset: its ZEROSET engine), Blender "
             f"{blender_report['blender']}, reference solver re-traces every disagreement. "
             f"Whole run {total:.1f} s (Blender {t_blender:.1f} s, comparison {t_compare:.1f} s); "
             f"claim {claim}.\n")
    md = ("# Blender's polygonisation against the exact surface\n\n"
          "Generated by `" + command + "`; see docs/blender.md for what the columns mean.\n\n"
          + table + "\n" + notes)
    with open(os.path.join(a.out, "polygonisation.md"), "w") as f:
        f.write(md)

    if not a.no_doc:
        with open(a.doc) as f:
            text = f.read()
        begin, end = "<!-- blender-poly:begin -->", "<!-- blender-poly:end -->"
        if begin in text and end in text:
            pre, rest = text.split(begin, 1)
            _, post = rest.split(end, 1)
            text = pre + begin + "\n" + table + "\n" + notes + end + post
            with open(a.doc, "w") as f:
                f.write(text)
        else:
            print(f"{a.doc} has no blender-poly markers; table not inserted", file=sys.stderr)
    print(f"wrote {a.out}/polygonisation.{{md,svg,json}} in {total:.1f} s "
          f"(Blender {t_blender:.1f} s, comparison {t_compare:.1f} s); claim {claim}")
    if not a.work:
        shutil.rmtree(work, ignore_errors=True)
    return 0 if r.returncode == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
