#!/usr/bin/env python3
"""The corpus side by side, as a user would look at it: for every POV-Ray sample scene that
tests/corpus/expected.txt lists as pass or skip, POV-Ray's render of the original, zeroset's
render and their difference (`zeroset compare`'s beauty images, 160x120), with the scene's path
and compare's verdict above them (the difference is white where a pixel is over compare's
beauty threshold), two scenes to a row, written as one PNG.

    tests/corpus/contact_sheet.py [--zeroset build/zeroset]
                                  [--out docs/images/corpus-contact-sheet.png]

Needs povray, povray-examples, oiiotool (openimageio-tools) and DejaVu Sans (fonts-dejavu-core),
all installed by .ci/setup.sh. Takes about 6 s a scene. Exits 1 if a compare could not run; a
failed compare is a verdict, shown on the sheet.
"""
import argparse
import pathlib
import re
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = pathlib.Path("/usr/share/doc/povray/examples")
INCLUDES = "/usr/share/povray-3.7/include"
FONT = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
W, H, PAD, LABEL = 160, 120, 4, 18


def scenes():
    for line in (ROOT / "tests/corpus/expected.txt").read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        path, status = line.split("\t")[:2]
        if status in ("pass", "beauty", "skip"):
            yield path, status == "skip"


def verdict(stdout):
    """compare's summary line, shortened: PASS, FAIL or geometry only (beauty over by N px)."""
    m = re.search(r"^compare .*?: (.*)$", stdout, re.M)
    if not m:
        return "no verdict"
    v = m.group(1)
    over = re.search(r"beauty not counted: (\d+) pixels over", v)
    if v.startswith("PASS on geometry only"):
        return f"geometry only; beauty {over.group(1)} px over" if over else "geometry only"
    return v.split(" (")[0]


def oiio(*args):
    subprocess.run(["oiiotool", *map(str, args)], check=True, capture_output=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--zeroset", default=str(ROOT / "build/zeroset"))
    ap.add_argument("--out", default=str(ROOT / "docs/images/corpus-contact-sheet.png"))
    a = ap.parse_args()
    zeroset = pathlib.Path(a.zeroset).resolve()
    cells, problems = [], 0
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        for i, (path, skip) in enumerate(scenes()):
            scene = EXAMPLES / path
            report = tmp / f"r{i}"
            cmd = [str(zeroset), "compare", str(scene), "-L", INCLUDES, "--report", str(report)]
            if skip:
                cmd.append("--skip-unsupported")
            r = subprocess.run(cmd, cwd=scene.parent, capture_output=True, text=True)
            images = [report / f for f in ("povray.beauty.png", "zeroset.beauty.png",
                                           "diff.beauty.png")]
            if r.returncode == 2 or not all(p.is_file() for p in images):
                print(f"{path}: compare could not run (exit {r.returncode})", file=sys.stderr)
                problems += 1
                continue
            text = f"{path}: {verdict(r.stdout)}"
            print(text)
            # A cell: the label over POV-Ray | zeroset | difference.
            cell = tmp / f"c{i}.png"
            label = tmp / f"l{i}.png"
            width = 3 * W + 2 * PAD
            oiio("--create", f"{width}x{LABEL}", 3,
                 "--text:x=2:y=14:size=12:color=1,1,1:font=" + FONT, text, "-o", label)
            oiio(*images, "--mosaic:pad=" + str(PAD), "3x1", "-o", tmp / f"m{i}.png")
            # --paste puts the first of the top two images onto the second.
            oiio(label, "--create", f"{width}x{H + LABEL}", 3, "--paste", "+0+0",
                 tmp / f"m{i}.png", "--swap", "--paste", f"+0+{LABEL}", "-o", cell)
            cells.append(cell)
        if not cells:
            print("no scene rendered", file=sys.stderr)
            return 1
        if len(cells) % 2:  # an even count fills the last row
            blank = tmp / "blank.png"
            oiio("--create", f"{3 * W + 2 * PAD}x{H + LABEL}", 3, "-o", blank)
            cells.append(blank)
        out = pathlib.Path(a.out)
        out.parent.mkdir(parents=True, exist_ok=True)
        oiio(*cells, "--mosaic:pad=12", f"2x{len(cells) // 2}", "-o", out)
    print(f"{out}: {len(cells)} cells (POV-Ray | zeroset | difference)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
