# An orthographic camera (POV-Ray's rule: with neither right nor up given, both are scaled by
# |look_at - location| / |direction| so the view matches the perspective one) over a torus, a
# sphere and a clipped paraboloid.
zeroset: 1
camera: { type: orthographic, location: [4, 6, -8], look_at: [0, 0, 0] }
lights: [ { position: [-6, 10, -8] }, { position: [8, 4, -4], color: [0.4, 0.4, 0.4] } ]
background: [0.08, 0.08, 0.1]
objects:
  - torus: { major: 1.5, minor: 0.4 }
    material: { color: [0.9, 0.6, 0.3], phong: 0.6 }
  - sphere: { center: [0, 0.6, 0], radius: 0.8 }
    material: { color: [0.4, 0.6, 0.95], phong: 0.6 }
  - paraboloid: { a: 1 }
    clipped_by: { box: { corner1: [-1, 0, -1], corner2: [1, 1, 1] } }
    material: { color: [0.5, 0.85, 0.5] }
    transform: [ { rotate: [180, 0, 0] }, { translate: [2.8, 0.2, 1.5] } ]
  - plane: { normal: [0, 1, 0], distance: -1.2 }
    material: { color: [0.6, 0.6, 0.6] }
