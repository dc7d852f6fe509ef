# Every kernel side by side at equal isolated radius 1 (threshold 0.6): each blob holds two points
# 1.7 apart, so the differences are in how they blend. Left to right, back row: pov, blender,
# wyvill; front row: nishimura, gaussian, inverse_square. Radii computed by solving k(1) = 0.6.
zeroset: 1
settings: { width: 480, height: 320 }
camera: { location: [0, 9, -14], look_at: [0, 0, 0.3], angle: 45 }
lights: [ { position: [-10, 15, -12] }, { position: [12, 4, -8], color: [0.3, 0.3, 0.35] } ]
background: [0.06, 0.06, 0.08]
materials:
  a: { color: [0.95, 0.55, 0.25], phong: 0.6, phong_size: 50 }
  b: { color: [0.35, 0.65, 0.95], phong: 0.6, phong_size: 50 }
objects:
  - name: pov
    blob:
      kernel: pov
      threshold: 0.6
      components:
        - { point: [-0.85, 0, 0], radius: 1.486954, strength: 2 }
        - { point: [0.85, 0, 0], radius: 1.486954, strength: 2 }
    material: a
    transform: [ { translate: [-4.2, 0, 2.2] } ]
  - name: blender
    blob:
      kernel: blender
      threshold: 0.6
      components:
        - { point: [-0.85, 0, 0], radius: 1.739283, strength: 2 }
        - { point: [0.85, 0, 0], radius: 1.739283, strength: 2 }
    material: b
    transform: [ { translate: [0.0, 0, 2.2] } ]
  - name: wyvill
    blob:
      kernel: wyvill
      threshold: 0.6
      components:
        - { point: [-0.85, 0, 0], radius: 2.291793, strength: 1 }
        - { point: [0.85, 0, 0], radius: 2.291793, strength: 1 }
    material: a
    transform: [ { translate: [4.2, 0, 2.2] } ]
  - name: nishimura
    blob:
      kernel: nishimura
      threshold: 0.6
      components:
        - { point: [-0.85, 0, 0], radius: 2.720759, strength: 1 }
        - { point: [0.85, 0, 0], radius: 2.720759, strength: 1 }
    material: b
    transform: [ { translate: [-4.2, 0, -1.8] } ]
  - name: gaussian
    blob:
      kernel: gaussian
      threshold: 0.6
      components:
        - { point: [-0.85, 0, 0], radius: 1.399148, strength: 1 }
        - { point: [0.85, 0, 0], radius: 1.399148, strength: 1 }
    material: a
    transform: [ { translate: [0.0, 0, -1.8] } ]
  - name: inverse_square
    blob:
      kernel: inverse_square
      threshold: 0.6
      components:
        - { point: [-0.85, 0, 0], radius: 1.000000, strength: 0.6 }
        - { point: [0.85, 0, 0], radius: 1.000000, strength: 0.6 }
    material: b
    transform: [ { translate: [4.2, 0, -1.8] } ]
