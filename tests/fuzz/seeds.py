#!/usr/bin/env python3
"""Seed corpora for the fuzz targets, from the project's scenes, POV-Ray's sample scenes and the
hard cases: seeds.py OUT writes OUT/<target>/ for every target in tests/fuzz."""
import glob
import os
import random
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
POV_SCENES = "/usr/share/povray-3.7/scenes"
MAX = 64 * 1024  # the targets skip bigger inputs


def write(folder, name, data):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data)


def main(out):
    native = os.path.join(out, "fuzz_scene_native")
    for p in sorted(glob.glob(os.path.join(ROOT, "scenes", "**", "*.yaml"), recursive=True)):
        data = open(p, "rb").read()
        if len(data) <= MAX:
            write(native, os.path.basename(p), data)

    pov = os.path.join(out, "fuzz_scene_pov")
    for p in sorted(glob.glob(os.path.join(POV_SCENES, "**", "*.pov"), recursive=True)):
        data = open(p, "rb").read()
        if len(data) <= MAX:
            write(pov, p[len(POV_SCENES) + 1:].replace("/", "_"), data)

    expr = os.path.join(out, "fuzz_expression")
    functions = {"x*x + y*y + z*z - 1", "sin(1/x) + y", "exp(exp(exp(x))) - 20 - y",
                 "pow(x, 3) - y^2 + abs(z) - 0.5", "max(abs(x), abs(y), abs(z)) - 1",
                 "sqrt(x*x + z*z) - 1 + 0.2*cos(8*atan2(x, z))", "x^2^3 - -y", "select(x, 1, -1) * y"}
    for p in glob.glob(os.path.join(ROOT, "scenes", "*.yaml")):
        functions.update(re.findall(r'function:\s*"([^"]*)"', open(p).read()))
    for i, f in enumerate(sorted(functions)):
        write(expr, "f%03d" % i, f.encode() + b"\n" + bytes(random.Random(i).randrange(256) for _ in range(12)))

    solvers = os.path.join(out, "fuzz_solvers")
    lines = [l.strip() for l in open(os.path.join(ROOT, "tests", "hardcases", "bench_input.txt"))
             if l.strip() and not l.startswith("#")]
    for i, line in enumerate(lines):
        write(solvers, "hard%03d" % i, b"T " + line.encode())
    rng = random.Random(1)
    for i in range(48):
        write(solvers, "bytes%03d" % i, bytes([rng.randrange(17), i % 4 | (i // 4 % 8) << 4]) +
              bytes(rng.randrange(256) for _ in range(rng.randrange(8, 160))))

    shapes = os.path.join(out, "fuzz_shapes")
    for family in range(11):
        for k in range(4):
            rng = random.Random(family * 10 + k)
            write(shapes, "family%02d_%d" % (family, k),
                  bytes([family]) + bytes(rng.randrange(256) for _ in range(200)))


if __name__ == "__main__":
    main(sys.argv[1])
