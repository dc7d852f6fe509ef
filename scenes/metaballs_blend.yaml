# The seed's figure: two points of POV-Ray's kernel blending as their distance varies (left to
# right: far apart, touching, merged). Threshold 0.6, R 2, s 2: each alone is a sphere of radius
# 1.345 = R √(1 − √(T/s)), where s(1 − r²/R²)² = T.
zeroset: 1
settings: { width: 480, height: 240 }
camera: { location: [0, 4, -22], look_at: [0, 0, 0], angle: 45 }
lights: [ { position: [-10, 15, -12] }, { position: [12, 4, -8], color: [0.3, 0.3, 0.35] } ]
background: [0.06, 0.06, 0.08]
materials:
  gold: { color: [0.95, 0.7, 0.25], phong: 0.6, phong_size: 50 }
objects:
  - name: far apart
    blob:
      kernel: pov
      threshold: 0.6
      components:
        - { point: [-1.8, 0, 0], radius: 2, strength: 2 }
        - { point: [1.8, 0, 0], radius: 2, strength: 2 }
    material: gold
    transform: [ { translate: [-7, 0, 0] } ]
  - name: touching
    blob:
      kernel: pov
      threshold: 0.6
      components:
        - { point: [-1.3, 0, 0], radius: 2, strength: 2 }
        - { point: [1.3, 0, 0], radius: 2, strength: 2 }
    material: gold
  - name: merged
    blob:
      kernel: pov
      threshold: 0.6
      components:
        - { point: [-0.8, 0, 0], radius: 2, strength: 2 }
        - { point: [0.8, 0, 0], radius: 2, strength: 2 }
    material: gold
    transform: [ { translate: [6.5, 0, 0] } ]
