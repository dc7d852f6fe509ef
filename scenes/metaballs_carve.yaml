# A negative component carving a hole: a POV-Ray-kernel slab of points with one negative point
# through its middle. Negative strength subtracts and does not grow the bounds.
zeroset: 1
settings: { width: 400, height: 300 }
camera: { location: [0, 7, -9], look_at: [0, 0, 0], angle: 45 }
lights: [ { position: [-10, 15, -12] }, { position: [12, 4, -8], color: [0.3, 0.3, 0.35] } ]
background: [0.06, 0.06, 0.08]
materials:
  clay: { color: [0.85, 0.45, 0.35], phong: 0.5, phong_size: 40 }
objects:
  - name: carved slab
    blob:
      kernel: pov
      threshold: 0.6
      components:
        - { point: [-1.5, 0, -1.5], radius: 2, strength: 1.2 }
        - { point: [0, 0, -1.5], radius: 2, strength: 1.2 }
        - { point: [1.5, 0, -1.5], radius: 2, strength: 1.2 }
        - { point: [-1.5, 0, 0], radius: 2, strength: 1.2 }
        - { point: [1.5, 0, 0], radius: 2, strength: 1.2 }
        - { point: [-1.5, 0, 1.5], radius: 2, strength: 1.2 }
        - { point: [0, 0, 1.5], radius: 2, strength: 1.2 }
        - { point: [1.5, 0, 1.5], radius: 2, strength: 1.2 }
        - { point: [0, 0, 0], radius: 2, strength: 1.2 }
        - { segment: [[0, -2, 0], [0, 2, 0]], radius: 1.4, strength: -5 }
    material: clay
