#!/usr/bin/env python3
"""Scale bench (docs/bench.md, "Scale"): cost per pixel against object count and against image size,
memory per object, for every family zeroset renders.

  python3 tests/bench/scale.py [--exe build/zeroset] [--out docs/bench/scale] [--quick]
                               [--families sphere,box,...] [--max-n N] [--timeout 60]
                               [--lock /tmp/zeroset-build.lock] [--from-csv] [--doc [docs/bench.md]]

Scenes (native YAML, generated here, deterministic: one seeded random.Random per scene):
N = 1, 10, ..., 100000 objects of one family on a jittered grid filling the cube [-1, 1]^3. The
grid has k = ceil(N^(1/3)) cells a side, N of the k^3 cells are picked at random, each object sits
at its cell's centre jittered by up to ±10% of the cell side c = 2/k, randomly rotated, scaled to a
bounding radius of 0.4 c (so the size shrinks as N^(-1/3) and the cube stays about as full: the
fraction of camera rays that hit something goes from 0.17-0.38 at N = 1 to ~0.9 at N = 100000,
column "hit"). One camera, one light, no reflection, one ray per pixel plus one shadow ray per hit.
Families (an "object" is):
  sphere, box, quadric (an ellipsoid given by its 10 coefficients), torus, poly (the quartic
  x^4+y^4+z^4 = 0.3 with a bounded_by box), superellipsoid, supertorus, ratioquadric (a
  ratio-ellipsoid, degree 6), isosurface (a sphere rippled by sin: interval arithmetic), csg (a
  box minus a sphere), blobs (N separate blobs of 2 components each), blob (ONE blob of N point
  components: the per-component BVH inside the blob is what scales), blobtree (ONE blob_tree whose
  blend node has N point leaves), mesh (ONE mesh of N tetrahedra = 4N triangles, inline).

Each scene is rendered by `zeroset render SCENE -o X.png --threads 1 --width W --height H
--progress none` as a whole process under /usr/bin/time -f "%e %M" (wall seconds, max RSS).
zeroset prints "WxH in T s" (its trace time: the tile loop only; parsing, building the shapes and
BVHs and writing the PNG are outside it), and the rays and hits. Reported: trace s/MP, whole-process
s/MP, setup = whole - trace (start-up, YAML parse, scene and BVH build, PNG write: zeroset does not
print the BVH build on its own), max RSS, memory per object = (RSS(N) - RSS(1)) / (N - 1) at the
largest N rendered. A render is killed after --timeout seconds (marked "timeout"); a larger N is
skipped ("skipped") when the previous one timed out or when extrapolating the last two whole-process
times predicts more than the timeout. Small renders are repeated (best of up to 3 while they take
under 2 s in all). Second sweep: image sizes 80x60 ... 1280x960 at one N (--sweep-n, 1000).

Outputs in --out: scale.csv (every run), scale.md (all tables), readme.md (the tables that
docs/bench.md holds, also printed; with --doc they are written there too), scale_trace.svg, scale_whole.svg, scale_rss.svg, scale_size.svg. With --lock FILE
the renders hold flock(FILE) (the same lock as flock(1)), released between renders every --hold
seconds (60), so a long sweep shares the machine in short holds; scene generation is outside it. Python 3 standard library only.
"""

import argparse
import csv
import fcntl
import math
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time

NS_FULL = [1, 10, 100, 1000, 10000, 100000]
SIZES_FULL = [(80, 60), (160, 120), (320, 240), (640, 480), (1280, 960)]

FAMILIES = ["sphere", "box", "quadric", "torus", "poly", "superellipsoid", "supertorus",
            "ratioquadric", "isosurface", "csg", "blobs", "blob", "blobtree", "mesh"]

COLORS = {
    "sphere": [0.85, 0.3, 0.25], "box": [0.3, 0.55, 0.9], "quadric": [0.9, 0.7, 0.2],
    "torus": [0.55, 0.8, 0.35], "poly": [0.75, 0.4, 0.85], "superellipsoid": [0.3, 0.8, 0.8],
    "supertorus": [0.9, 0.5, 0.3], "ratioquadric": [0.6, 0.6, 0.9], "isosurface": [0.8, 0.8, 0.5],
    "csg": [0.9, 0.45, 0.6], "blobs": [0.5, 0.85, 0.6], "blob": [0.85, 0.8, 0.7],
    "blobtree": [0.35, 0.8, 0.55], "mesh": [0.8, 0.6, 0.4],
}

HEADER = """zeroset: 1
camera: {{ location: [1.2, 1.5, -3.0], look_at: [0, 0, 0], angle: 42 }}
lights: [ {{ position: [-5, 8, -6] }} ]
background: [0.05, 0.05, 0.07]
materials:
  m: {{ color: {color}, phong: 0.3, phong_size: 30 }}
objects:
"""


def f(x):
    return f"{x:.6g}"


def v3(p):
    return f"[{f(p[0])}, {f(p[1])}, {f(p[2])}]"


def rot_matrix(a, b, c):
    """POV-Ray's rotate <a, b, c> (degrees, about x, then y, then z) as rows of a 3x3 matrix."""
    a, b, c = (math.radians(t) for t in (a, b, c))
    ca, sa, cb, sb, cc, sc = math.cos(a), math.sin(a), math.cos(b), math.sin(b), math.cos(c), math.sin(c)
    rx = [[1, 0, 0], [0, ca, -sa], [0, sa, ca]]
    ry = [[cb, 0, sb], [0, 1, 0], [-sb, 0, cb]]
    rz = [[cc, -sc, 0], [sc, cc, 0], [0, 0, 1]]

    def mul(p, q):
        return [[sum(p[i][k] * q[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    return mul(rz, mul(ry, rx))


def apply(m, p):
    return [m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] for i in range(3)]


def placements(n, seed):
    """n (centre, size, rotation) on a jittered grid in [-1, 1]^3; size = bounding radius."""
    rng = random.Random(seed)
    k = 1
    while k ** 3 < n:
        k += 1
    c = 2.0 / k
    out = []
    for cell in sorted(rng.sample(range(k ** 3), n)):
        i, j, l = cell % k, (cell // k) % k, cell // (k * k)
        centre = [-1 + (q + 0.5 + rng.uniform(-0.1, 0.1)) * c for q in (i, j, l)]
        rot = [rng.uniform(0, 360) for _ in range(3)]
        out.append((centre, 0.4 * c, rot))
    return out


def xf(centre, s, rot):
    return (f"    transform: [ {{ rotate: {v3(rot)} }}, {{ scale: {f(s)} }}, "
            f"{{ translate: {v3(centre)} }} ]\n")


# Per-object families: the object at bounding radius about 1, then rotate, scale, translate.
UNIT = {
    "box": "  - box: [[-0.55, -0.55, -0.55], [0.55, 0.55, 0.55]]\n",
    "quadric": "  - quadric: { coefficients: [1, 2.25, 4, 0, 0, 0, 0, 0, 0, -1] }\n",
    "torus": "  - torus: { major: 0.7, minor: 0.3 }\n",
    "poly": ("  - poly: { expression: \"x^4 + y^4 + z^4 - 0.3\" }\n"
             "    bounded_by: { box: [[-0.75, -0.75, -0.75], [0.75, 0.75, 0.75]] }\n"),
    "superellipsoid": "  - superellipsoid: { e: 0.5, n: 0.5, radii: [0.55, 0.55, 0.55] }\n",
    "supertorus": "  - supertorus: { major: 0.68, minor: 0.25, e: 0.5, n: 0.5 }\n",
    "ratioquadric": "  - ratioquadric: { shape: ellipsoid, e: 0.5, n: 0.5, radii: [0.55, 0.55, 0.55] }\n",
    "isosurface": ("  - isosurface:\n"
                   "      function: \"x*x + y*y + z*z - 0.45 + 0.08*sin(9*x)*sin(9*y)*sin(9*z)\"\n"
                   "      contained_by: { sphere: { radius: 0.95 } }\n"),
    "csg": ("  - difference:\n"
            "      - box: [[-0.55, -0.55, -0.55], [0.55, 0.55, 0.55]]\n"
            "      - sphere: { radius: 0.7 }\n"),
}

# A pov-kernel point component of radius R alone has its surface at 0.475 R (threshold 0.6, s = 1).
BLOB_R = 0.8 / 0.4746


def scene_text(family, n, seed=2026):
    parts = [HEADER.format(color=COLORS[family])]
    pl = placements(n, seed)
    if family == "sphere":
        for centre, s, _ in pl:
            parts.append(f"  - sphere: {{ center: {v3(centre)}, radius: {f(s)} }}\n    material: m\n")
    elif family in UNIT:
        for centre, s, rot in pl:
            parts.append(UNIT[family] + "    material: m\n" + xf(centre, s, rot))
    elif family == "blobs":
        for centre, s, rot in pl:
            ax = apply(rot_matrix(*rot), [0.35 * s, 0, 0])
            a = [centre[i] + ax[i] for i in range(3)]
            b = [centre[i] - ax[i] for i in range(3)]
            r = f(1.2 * s)
            parts.append(f"  - blob:\n      kernel: pov\n      threshold: 0.6\n      components:\n"
                         f"        - {{ point: {v3(a)}, radius: {r}, strength: 1 }}\n"
                         f"        - {{ point: {v3(b)}, radius: {r}, strength: 1 }}\n"
                         f"    material: m\n")
    elif family == "blob":
        parts.append("  - blob:\n      kernel: pov\n      threshold: 0.6\n      components:\n")
        for centre, s, _ in pl:
            parts.append(f"        - {{ point: {v3(centre)}, radius: {f(BLOB_R * s)}, strength: 1 }}\n")
        parts.append("    material: m\n")
    elif family == "blobtree":
        parts.append("  - blob_tree:\n      kernel: pov\n      threshold: 0.6\n      root:\n        blend:\n")
        for centre, s, _ in pl:
            parts.append(f"          - {{ point: {v3(centre)}, radius: {f(BLOB_R * s)}, strength: 1 }}\n")
        parts.append("    material: m\n")
    elif family == "mesh":
        tet = [[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]]
        faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]]
        verts, tris = [], []
        for centre, s, rot in pl:
            m = rot_matrix(*rot)
            base = len(verts)
            for p in tet:
                q = apply(m, [t * s / math.sqrt(3) for t in p])
                verts.append(v3([centre[i] + q[i] for i in range(3)]))
            for t in faces:
                tris.append(f"[{base + t[0]}, {base + t[1]}, {base + t[2]}]")
        parts.append("  - mesh:\n      vertices:\n")
        parts.extend(f"        - {p}\n" for p in verts)
        parts.append("      triangles:\n")
        parts.extend(f"        - {t}\n" for t in tris)
        parts.append("    material: m\n")
    else:
        raise ValueError(family)
    return "".join(parts)


STAT_TIME = re.compile(r"(\d+)x(\d+) in ([0-9.]+) s on (\d+) thread")
STAT_RAYS = re.compile(r"rays: (\d+) camera, (\d+) shadow, (\d+) reflection; (\d+) hits")


class Lock:
    """flock(2) on a file, the lock flock(1) takes: acquired before a render, released between
    renders once it has been held for `hold` seconds (so others get the machine in between)."""

    def __init__(self, path, hold):
        self.path, self.hold = path, hold
        self.fd, self.since = None, 0.0

    def acquire(self):
        if self.path and self.fd is None:
            self.fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o666)
            fcntl.flock(self.fd, fcntl.LOCK_EX)
            self.since = time.time()

    def maybe_release(self, force=False):
        if self.fd is not None and (force or time.time() - self.since >= self.hold):
            fcntl.flock(self.fd, fcntl.LOCK_UN)
            os.close(self.fd)
            self.fd = None


def render_once(args, scene, w, h, tmp):
    """One whole process. Returns dict(status, trace, whole, rss_kb, hits, camera) or status only."""
    tfile = os.path.join(tmp, "time.txt")
    cmd = ["/usr/bin/time", "-f", "%e %M", "-o", tfile, args.exe, "render", scene,
           "-o", os.path.join(tmp, "out.png"), "--threads", "1", "--width", str(w),
           "--height", str(h), "--progress", "none"]
    args.lock_obj.acquire()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         start_new_session=True)
    try:
        out, err = p.communicate(timeout=args.timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, 9)
        p.communicate()
        return {"status": "timeout"}
    finally:
        args.lock_obj.maybe_release()
    if p.returncode != 0:
        sys.stderr.write(err)
        return {"status": f"error {p.returncode}"}
    with open(tfile) as fh:
        line = fh.read().strip().splitlines()[-1].split()
    mt, mr = STAT_TIME.search(err), STAT_RAYS.search(err)
    if not mt or not mr:
        sys.stderr.write(err)
        return {"status": "no stats"}
    return {"status": "ok", "trace": float(mt.group(3)), "whole": float(line[0]),
            "rss_kb": int(line[1]), "camera": int(mr.group(1)), "hits": int(mr.group(4))}


def render(args, scene, w, h, tmp):
    """Best of up to --repeat runs while they take under 2 s in all: the least trace time and the
    least whole-process time (with that run's RSS)."""
    best, spent = None, 0.0
    for _ in range(args.repeat):
        r = render_once(args, scene, w, h, tmp)
        if r["status"] != "ok":
            return r
        spent += r["whole"]
        if best is None:
            best = r
        else:
            trace = min(best["trace"], r["trace"])
            if r["whole"] < best["whole"]:
                best = r
            best["trace"] = trace
        if spent > 2.0:
            break
    return best


def row(family, n, w, h, r, sweep):
    mp = w * h / 1e6
    d = {"sweep": sweep, "family": family, "n": n, "width": w, "height": h,
         "status": r["status"]}
    if r["status"] == "ok":
        d.update({"trace_s": f"{r['trace']:.3f}", "whole_s": f"{r['whole']:.2f}",
                  "setup_s": f"{max(0.0, r['whole'] - r['trace']):.2f}",
                  "trace_s_per_mp": f"{r['trace'] / mp:.4g}", "whole_s_per_mp": f"{r['whole'] / mp:.4g}",
                  "rss_mb": f"{r['rss_kb'] / 1024:.1f}", "hit_fraction": f"{r['hits'] / r['camera']:.3f}"})
    return d


FIELDS = ["sweep", "family", "n", "width", "height", "status", "trace_s", "whole_s", "setup_s",
          "trace_s_per_mp", "whole_s_per_mp", "rss_mb", "hit_fraction", "scene_bytes"]


# ---------------------------------------------------------------------------------------------
# SVG log-log plots

PALETTE = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2",
           "#7f7f7f", "#bcbd22", "#17becf", "#393b79", "#ad494a", "#637939", "#843c39"]
DASHES = ["", "6,3", "2,2", "8,3,2,3"]


def svg_plot(path, title, xlabel, ylabel, series, xfmt=None):
    """series: [(label, [(x, y), ...])]; log-log axes with decade ticks, legend on the right."""
    pts = [p for _, s in series for p in s if p[0] > 0 and p[1] > 0]
    if not pts:
        return
    W, H, L, R, T, B = 820, 500, 78, 190, 40, 56
    pw, ph = W - L - R, H - T - B
    lx0 = math.floor(math.log10(min(p[0] for p in pts)) + 1e-9)
    lx1 = math.ceil(math.log10(max(p[0] for p in pts)) - 1e-9)
    ly0 = math.floor(math.log10(min(p[1] for p in pts)) + 1e-9)
    ly1 = math.ceil(math.log10(max(p[1] for p in pts)) - 1e-9)
    if lx1 == lx0:
        lx1 += 1
    if ly1 == ly0:
        ly1 += 1

    def X(x):
        return L + (math.log10(x) - lx0) / (lx1 - lx0) * pw

    def Y(y):
        return T + ph - (math.log10(y) - ly0) / (ly1 - ly0) * ph

    o = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" '
         f'viewBox="0 0 {W} {H}" font-family="sans-serif" font-size="12">',
         f'<rect width="{W}" height="{H}" fill="white"/>',
         f'<text x="{L + pw / 2}" y="22" text-anchor="middle" font-size="15">{title}</text>']
    for e in range(lx0, lx1 + 1):
        x = X(10 ** e)
        if e < lx1:
            for m in range(2, 10):
                xm = X(m * 10 ** e)
                o.append(f'<line x1="{xm:.1f}" y1="{T}" x2="{xm:.1f}" y2="{T + ph}" stroke="#f0f0f0"/>')
        o.append(f'<line x1="{x:.1f}" y1="{T}" x2="{x:.1f}" y2="{T + ph}" stroke="#d8d8d8"/>')
        lab = xfmt(10 ** e) if xfmt else f"10<tspan dy='-6' font-size='9'>{e}</tspan>"
        o.append(f'<text x="{x:.1f}" y="{T + ph + 18}" text-anchor="middle">{lab}</text>')
    for e in range(ly0, ly1 + 1):
        y = Y(10 ** e)
        if e < ly1:
            for m in range(2, 10):
                ym = Y(m * 10 ** e)
                o.append(f'<line x1="{L}" y1="{ym:.1f}" x2="{L + pw}" y2="{ym:.1f}" stroke="#f0f0f0"/>')
        o.append(f'<line x1="{L}" y1="{y:.1f}" x2="{L + pw}" y2="{y:.1f}" stroke="#d8d8d8"/>')
        o.append(f'<text x="{L - 8}" y="{y + 4:.1f}" text-anchor="end">10<tspan dy="-6" '
                 f'font-size="9">{e}</tspan></text>')
    o.append(f'<rect x="{L}" y="{T}" width="{pw}" height="{ph}" fill="none" stroke="black"/>')
    o.append(f'<text x="{L + pw / 2}" y="{H - 14}" text-anchor="middle">{xlabel}</text>')
    o.append(f'<text x="18" y="{T + ph / 2}" text-anchor="middle" '
             f'transform="rotate(-90 18 {T + ph / 2})">{ylabel}</text>')
    for i, (label, s) in enumerate(series):
        col, dash = PALETTE[i % len(PALETTE)], DASHES[(i // 7) % len(DASHES)]
        s = [p for p in s if p[0] > 0 and p[1] > 0]
        da = f' stroke-dasharray="{dash}"' if dash else ""
        if len(s) > 1:
            d = " ".join(f"{X(x):.1f},{Y(y):.1f}" for x, y in s)
            o.append(f'<polyline points="{d}" fill="none" stroke="{col}" stroke-width="1.8"{da}/>')
        for x, y in s:
            o.append(f'<circle cx="{X(x):.1f}" cy="{Y(y):.1f}" r="2.8" fill="{col}"/>')
        ly = T + 10 + i * 18
        o.append(f'<line x1="{L + pw + 14}" y1="{ly}" x2="{L + pw + 40}" y2="{ly}" stroke="{col}" '
                 f'stroke-width="1.8"{da}/>')
        o.append(f'<circle cx="{L + pw + 27}" cy="{ly}" r="2.8" fill="{col}"/>')
        o.append(f'<text x="{L + pw + 46}" y="{ly + 4}">{label}</text>')
    o.append("</svg>")
    with open(path, "w") as fh:
        fh.write("\n".join(o) + "\n")


# ---------------------------------------------------------------------------------------------
# Tables

def fmt_n(n):
    return f"{n:,}"


def tables(rows, ns, sizes, sweep_n, base):
    """Returns (readme markdown, full markdown) and the memory per object per family."""
    rows = [dict(r) for r in rows]  # the derived columns below stay out of the caller's rows
    fams = [fam for fam in FAMILIES if any(r["family"] == fam for r in rows)]
    byn = {(r["family"], int(r["n"])): r for r in rows if r["sweep"] == "n"}
    bys = {(r["family"], int(r["width"])): r for r in rows if r["sweep"] == "size"}

    def cell(r, key):
        if r is None:
            return "–"
        if r["status"] != "ok":
            return r["status"]
        return r.get(key, "–")

    mem = {}
    for fam in fams:
        ok = [int(r["n"]) for (ff, n), r in byn.items() if ff == fam and r["status"] == "ok"]
        if 1 in ok and max(ok) > 1:
            nmax = max(ok)
            d = (float(byn[(fam, nmax)]["rss_mb"]) - float(byn[(fam, 1)]["rss_mb"])) * 1048576
            mem[fam] = (nmax, d / (nmax - 1))
    w, h = base
    head = "| family | " + " | ".join(f"N={fmt_n(n)}" for n in ns) + " | bytes/object (at N) |"
    sep = "|---|" + "---|" * (len(ns) + 1)

    def ntable(key):
        out = [head, sep]
        for fam in fams:
            m = mem.get(fam)
            ms = f"{m[1]:,.0f} ({fmt_n(m[0])})" if m else "–"
            out.append(f"| {fam} | " + " | ".join(cell(byn.get((fam, n)), key) for n in ns) + f" | {ms} |")
        return out

    for r in rows:  # trace time per camera ray that hit something: the coverage divided out
        if r["status"] == "ok" and float(r["hit_fraction"]) > 0:
            hits = float(r["hit_fraction"]) * int(r["width"]) * int(r["height"])
            r["us_per_hit"] = f"{float(r['trace_s']) / hits * 1e6:.3g}"
    md = [f"Trace seconds per megapixel ({w}×{h}, 1 thread; zeroset's printed render time):", ""]
    md += ntable("trace_s_per_mp")
    md += ["", "Trace microseconds per camera ray that hits (the same runs divided by their hits, "
           "which removes the growing coverage of the image: 0.1–0.4 at N = 1, ~0.9 at 100,000):", ""]
    md += ntable("us_per_hit")
    md += ["", f"Whole process seconds per megapixel ({w}×{h}: start-up, parse, build, trace, PNG):", ""]
    md += ntable("whole_s_per_mp")
    readme = list(md)
    if sizes:
        md += ["", f"Trace seconds per megapixel against image size (N = {fmt_n(sweep_n)}):", ""]
        md += ["| family | " + " | ".join(f"{a}×{b}" for a, b in sizes) + " |",
               "|---|" + "---|" * len(sizes)]
        for fam in fams:
            if any((fam, a) in bys for a, _ in sizes):
                md.append(f"| {fam} | " + " | ".join(cell(bys.get((fam, a)), "trace_s_per_mp")
                                                       for a, _ in sizes) + " |")
        readme += md[len(readme):]
    full = ["# Scale bench", "", "`python3 tests/bench/scale.py` (see its docstring for the scenes).", ""]
    full += md + ["", "Every run:", "",
                  "| sweep | family | N | size | status | trace s | whole s | setup s | trace s/MP | "
                  "whole s/MP | max RSS MB | hit fraction | scene bytes |",
                  "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        full.append("| " + " | ".join([r["sweep"], r["family"], fmt_n(int(r["n"])),
                                        f"{r['width']}×{r['height']}", r["status"]] +
                                       [r.get(k, "") for k in FIELDS[6:]]) + " |")
    return "\n".join(readme) + "\n", "\n".join(full) + "\n", mem


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--exe", default="build/zeroset")
    ap.add_argument("--out", default="docs/bench/scale")
    ap.add_argument("--quick", action="store_true", help="N up to 1000, two small sizes")
    ap.add_argument("--families", default=",".join(FAMILIES))
    ap.add_argument("--max-n", type=int, default=None)
    ap.add_argument("--width", type=int, default=320)
    ap.add_argument("--height", type=int, default=240)
    ap.add_argument("--sweep-n", type=int, default=None, help="N of the image-size sweep (1000)")
    ap.add_argument("--no-size-sweep", action="store_true")
    ap.add_argument("--timeout", type=float, default=60)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--lock", default=None, help="flock this file while rendering")
    ap.add_argument("--hold", type=float, default=60,
                    help="with --lock: release it between renders after holding it this long (s)")
    ap.add_argument("--keep", default=None, help="keep the scenes and images in this folder")
    ap.add_argument("--no-plots", action="store_true")
    ap.add_argument("--from-csv", action="store_true",
                    help="render nothing: rebuild the tables and plots from OUT/scale.csv")
    ap.add_argument("--doc", nargs="?", default=None, const="docs/bench.md",
                    help="replace the lines between '<!-- scale:begin -->' and '<!-- scale:end -->' "
                         "in this file (default: docs/bench.md) by the tables of readme.md")
    ap.add_argument("--sweeps", default="n,size", help="which sweeps to run: n, size or both")
    ap.add_argument("--merge", action="store_true",
                    help="keep the rows of other families from an existing OUT/scale.csv")
    args = ap.parse_args()

    fams = [x for x in args.families.split(",") if x]
    for fam in fams:
        if fam not in FAMILIES:
            ap.error(f"unknown family {fam} (known: {', '.join(FAMILIES)})")
    ns = [n for n in NS_FULL if n <= (args.max_n or (1000 if args.quick else NS_FULL[-1]))]
    sizes = [] if args.no_size_sweep else (SIZES_FULL[:2] if args.quick else SIZES_FULL)
    sweep_n = args.sweep_n or min(1000, ns[-1])
    if not shutil.which(args.exe) and not os.path.exists(args.exe):
        ap.error(f"no zeroset at {args.exe}")
    args.exe = os.path.abspath(args.exe)
    args.lock_obj = Lock(args.lock, args.hold)
    os.makedirs(args.out, exist_ok=True)
    tmp = args.keep or tempfile.mkdtemp(prefix="zeroset-scale-")
    os.makedirs(tmp, exist_ok=True)
    t_start = time.time()
    rows = []

    def run(fam, n, w, h, sweep):
        path = os.path.join(tmp, f"{fam}_{n}.yaml")
        if not os.path.exists(path):
            with open(path, "w") as fh:
                fh.write(scene_text(fam, n))
        r = render(args, path, w, h, tmp)
        if args.keep and r["status"] == "ok":
            os.replace(os.path.join(tmp, "out.png"), os.path.join(tmp, f"{fam}_{n}_{w}x{h}.png"))
        d = row(fam, n, w, h, r, sweep)
        d["scene_bytes"] = str(os.path.getsize(path))
        rows.append(d)
        msg = (f"trace {d['trace_s']} s, whole {d['whole_s']} s, {d['rss_mb']} MB, hit {d['hit_fraction']}"
               if r["status"] == "ok" else r["status"])
        print(f"[{time.time() - t_start:6.1f} s] {sweep} {fam:14s} N={n:<7d} {w}x{h}: {msg}", flush=True)
        return r

    def write_out():
        all_rows = list(rows)
        pf = fams
        if args.merge and os.path.exists(os.path.join(args.out, "scale.csv")):
            with open(os.path.join(args.out, "scale.csv")) as fh:
                old = [r for r in csv.DictReader(fh)
                       if r["family"] not in fams or r["sweep"] not in sweeps]
            all_rows = old + all_rows
            pf = [fam for fam in FAMILIES if any(r["family"] == fam for r in all_rows)]
        all_rows.sort(key=lambda r: (r["sweep"] != "n", FAMILIES.index(r["family"]), int(r["n"]),
                                 int(r["width"])))
        csv_path = os.path.join(args.out, "scale.csv")
        with open(csv_path + ".tmp", "w", newline="") as fh:  # renamed when complete
            wr = csv.DictWriter(fh, fieldnames=FIELDS, extrasaction="ignore")
            wr.writeheader()
            wr.writerows(all_rows)
        os.replace(csv_path + ".tmp", csv_path)
        readme, full, mem = tables(all_rows, ns, sizes, sweep_n, (args.width, args.height))
        total = time.time() - t_start
        tline = f"\nTotal run time of the script: {total:.0f} s.\n"
        md_path = os.path.join(args.out, "scale.md")
        if args.from_csv and os.path.exists(md_path):  # keep the rendering run's time
            with open(md_path) as fh:
                tline = "".join("\n" + l for l in fh if l.startswith("Total run time")) or tline
        full += tline
        with open(os.path.join(args.out, "scale.md"), "w") as fh:
            fh.write(full)
        with open(os.path.join(args.out, "readme.md"), "w") as fh:
            fh.write(readme)
        if not args.no_plots:
            ok = [r for r in all_rows if r["status"] == "ok"]
            mp = args.width * args.height / 1e6
            for key, name, lab in [("trace_s_per_mp", "scale_trace.svg", "trace seconds per megapixel"),
                                   ("whole_s_per_mp", "scale_whole.svg", "whole-process seconds per megapixel"),
                                   ("rss_mb", "scale_rss.svg", "max RSS (MB)")]:
                series = [(fam, [(int(r["n"]), float(r[key])) for r in ok
                                 if r["family"] == fam and r["sweep"] == "n"]) for fam in pf]
                svg_plot(os.path.join(args.out, name),
                         f"{lab} against object count ({args.width}×{args.height}, 1 thread)",
                         "objects N (blob, blobtree: components; mesh: tetrahedra)", lab, series)
            series = [(fam, [(int(r["width"]) * int(r["height"]), float(r["trace_s_per_mp"])) for r in ok
                             if r["family"] == fam and r["sweep"] == "size"]) for fam in pf]
            svg_plot(os.path.join(args.out, "scale_size.svg"),
                     f"trace seconds per megapixel against image size (N = {sweep_n:,}, 1 thread)",
                     "pixels", "trace seconds per megapixel", series)
            del mp

        return readme, mem, total

    sweeps = args.sweeps.split(",")
    if args.from_csv:
        args.merge, fams = True, []
    too_slow = set()  # families whose N-sweep could not render sweep_n
    for fam in (fams if "n" in sweeps else []):
        hist = []
        for n in ns:
            if hist and hist[-1]["status"] != "ok":
                rows.append(row(fam, n, args.width, args.height, {"status": "skipped"}, "n"))
                continue
            if len(hist) >= 2:
                a, b = hist[-2]["whole"], hist[-1]["whole"]
                if b * max(1.0, b / a) > args.timeout:
                    rows.append(row(fam, n, args.width, args.height, {"status": "skipped"}, "n"))
                    hist.append({"status": "skipped"})
                    continue
            hist.append(run(fam, n, args.width, args.height, "n"))
        write_out()
    prev = []
    if args.merge and os.path.exists(os.path.join(args.out, "scale.csv")):
        with open(os.path.join(args.out, "scale.csv")) as fh:
            prev = [r for r in csv.DictReader(fh) if r["sweep"] == "n"]
    for r in (rows if "n" in sweeps else prev):
        if int(r["n"]) == sweep_n and r["status"] != "ok":
            too_slow.add(r["family"])
    for fam in (fams if "size" in sweeps else []):
        for w, h in sizes:
            if fam in too_slow:
                rows.append(row(fam, sweep_n, w, h, {"status": "skipped"}, "size"))
                continue
            r = run(fam, sweep_n, w, h, "size")
            if r["status"] != "ok":
                too_slow.add(fam)
        write_out()
    args.lock_obj.maybe_release(force=True)
    readme, mem, total = write_out()
    if args.doc:
        with open(args.doc) as fh:
            text = fh.read()
        a, b = "<!-- scale:begin -->\n", "<!-- scale:end -->"
        i, j = text.index(a) + len(a), text.index(b)
        with open(args.doc, "w") as fh:
            fh.write(text[:i] + readme + text[j:])

    if not args.keep:
        shutil.rmtree(tmp, ignore_errors=True)
    sys.stdout.write("\n" + readme)
    if mem:
        print("\nMemory per object (max RSS growth / (N - 1) at the largest N):")
        for fam, (n, b) in mem.items():
            print(f"  {fam}: {b:,.0f} bytes (N = {n:,})")
    print(f"\nTotal run time: {total:.0f} s; outputs in {args.out}")
    return 0 if all(r["status"] in ("ok", "timeout", "skipped") for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
