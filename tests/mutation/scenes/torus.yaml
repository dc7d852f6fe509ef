# Mutation tests (tests/mutation): a ring torus seen nearly edge-on, so that many rays through it
# cross its tube twice (four roots); the torus-sheet mutant loses the near pair.
zeroset: 1
camera: { location: [0, 0.7, -6], look_at: [0, 0, 0], angle: 40 }
lights: [ { position: [-5, 8, -6] } ]
background: [0.1, 0.1, 0.15]
objects:
  - torus: { major: 1.5, minor: 0.45 }
    transform: [ { rotate: [-4, 0, 0] } ]
    material: { color: [0.3, 0.7, 0.95], phong: 0.6, phong_size: 50 }
