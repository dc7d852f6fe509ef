# Mutation tests (tests/mutation): a blob of three components against the background; the first
# is a bump on the side of the other two, which the blob-component mutant weakens or drops.
zeroset: 1
camera: { location: [0, 2, -7], look_at: [0, 0.3, 0], angle: 40 }
lights: [ { position: [-5, 8, -6] } ]
background: [0.1, 0.1, 0.15]
objects:
  - blob:
      kernel: pov
      threshold: 0.6
      components:
        - { point: [1.6, 0.9, -0.4], radius: 1.1, strength: 1.5 }
        - { point: [-0.7, 0, 0], radius: 2, strength: 2 }
        - { point: [0.7, 0, 0], radius: 2, strength: 2 }
    material: { color: [0.9, 0.7, 0.2], phong: 0.5, phong_size: 40 }
