# The Batman curve (J. M. Register, 2011) as a 2D region max(y - U(|x|), L(|x|) - y, |x| - 7) < 0,
# extruded to |z| <= depth/2. Its boundary has vertical tangents at |x| = 0, 2, 3, 4 and 7, where the
# gradient is unbounded; the interval method needs no bound and leaves no holes there.
zeroset: 1
settings: { width: 480, height: 300 }
camera: { location: [0, 2, -14], look_at: [0, 0, 0], angle: 70 }
lights: [ { position: [-10, 14, -14] }, { position: [10, 4, -10], color: [0.35, 0.35, 0.4] } ]
background: [0.08, 0.08, 0.1]
objects:
  - name: batman
    batman: { depth: 1.5 }
    material: { color: [0.95, 0.8, 0.2], phong: 0.6, phong_size: 50 }
    transform: [ { rotate: [15, -25, 0] } ]
  - plane: { normal: [0, 1, 0], distance: -4 }
    material: { color: [0.5, 0.5, 0.55] }
