# Blends and transforms: a Blender-kernel blob under non-uniform scale and rotation, cut by a CSG
# difference (its interior shows); a max blend (union-like: each component keeps its own surface)
# and a min blend (intersection-like: a lens where both supports exceed the threshold).
zeroset: 1
settings: { width: 400, height: 300 }
background: [0.06, 0.06, 0.08]
materials:
  m: { color: [0.8, 0.75, 0.55], phong: 0.5, phong_size: 40 }
camera: { location: [0, 5, -9], look_at: [0, 0, 0], angle: 45 }
lights: [ { position: [-10, 15, -12] } ]
objects:
  - name: cut blob
    material: m
    difference:
      - blob:
          kernel: blender
          components:
            - { point: [-1, 0, 0], radius: 2, strength: 2 }
            - { point: [1, 0, 0], radius: 2, strength: 2 }
            - { ellipsoid: [0, 1, 0], size: [1, 0.5, 0.5], radius: 1.5, strength: 1 }
        transform: [ { scale: [1.2, 0.8, 1] }, { rotate: [0, 30, 10] } ]
      - box: [[-3, 0.2, -3], [3, 3, 0]]
  - material: m
    blob:
      kernel: wyvill
      blend: max
      components:
        - { point: [0, 0, 0], radius: 1.5, strength: 1 }
        - { segment: [[0, 0, 0], [1, 1, 0]], radius: 0.8, strength: 1 }
    transform: [ { scale: [1, 1.5, 1] }, { translate: [-3, 0, 1] } ]
  - material: m
    blob:
      kernel: pov
      blend: min
      threshold: 0.3
      components:
        - { point: [0, 0, 0], radius: 1.5, strength: 1 }
        - { point: [0.8, 0, 0], radius: 1.5, strength: 1 }
    transform: [ { translate: [3, 0, 1] } ]
