"""Writes a 1,000,000-triangle binary PLY (a rippled sphere) and a scene that renders it, for timing
the whole `zeroset render` of a million-triangle file (docs/scene-format.md, "Triangle meshes"):
  python3 tests/bench/big_mesh.py /tmp/big && /usr/bin/time -v build/zeroset render \
      /tmp/big/big.yaml -o /tmp/big/big.png --width 640 --height 480"""

import array
import math
import os
import sys

out = sys.argv[1] if len(sys.argv) > 1 else "big-mesh"
os.makedirs(out, exist_ok=True)
nu, nv = 1000, 500  # 2 * nu * nv triangles (the poles' degenerate ones included)
verts = array.array("f")
for j in range(nv + 1):
    th = math.pi * j / nv
    for i in range(nu):
        ph = 2 * math.pi * i / nu
        r = 1 + 0.05 * math.sin(7 * ph) * math.sin(5 * th)
        verts.extend((r * math.sin(th) * math.cos(ph), r * math.cos(th), r * math.sin(th) * math.sin(ph)))
tris = array.array("i")
for j in range(nv):
    for i in range(nu):
        a, b = j * nu + i, j * nu + (i + 1) % nu
        tris.extend((a, a + nu, b, b, a + nu, b + nu))
nt = len(tris) // 3
faces = bytearray(13 * nt)
faces[0::13] = b"\x03" * nt
tb = tris.tobytes()
for k in range(12):
    faces[1 + k::13] = tb[k::12]
with open(os.path.join(out, "big.ply"), "wb") as f:
    f.write((f"ply\nformat binary_little_endian 1.0\nelement vertex {len(verts) // 3}\n"
             "property float x\nproperty float y\nproperty float z\n"
             f"element face {nt}\nproperty list uchar int vertex_indices\nend_header\n").encode())
    f.write(verts.tobytes())
    f.write(bytes(faces))
with open(os.path.join(out, "big.yaml"), "w") as f:
    f.write("zeroset: 1\ncamera: { location: [0, 0.5, -3.2], look_at: [0, 0, 0], angle: 45 }\n"
            "lights: [ { position: [5, 8, -6] } ]\nobjects:\n  - mesh: { file: big.ply }\n"
            "    material: { color: [0.9, 0.7, 0.3], phong: 0.4 }\n")
print(f"wrote {out}/big.ply ({nt} triangles) and {out}/big.yaml")
