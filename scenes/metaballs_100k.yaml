# 100,000 POV-Ray-kernel components, generated deterministically (a seeded LCG, see
# docs/scene-format.md) in a 16-unit cube: a foam whose outer layer the camera sees. The BVH over
# the supports keeps each ray to the components near it.
#   zeroset render scenes/metaballs_100k.yaml --width 640 --height 480 -o foam.png
zeroset: 1
settings: { width: 640, height: 480 }
camera: { location: [18, 16, -26], look_at: [0, 0, 0], angle: 45 }
lights: [ { position: [-20, 40, -30] }, { position: [30, 10, -20], color: [0.3, 0.3, 0.35] } ]
background: [0.06, 0.06, 0.08]
materials:
  foam: { color: [0.85, 0.8, 0.7], phong: 0.4, phong_size: 30 }
objects:
  - name: foam
    blob:
      kernel: pov
      threshold: 0.6
      generate: { count: 100000, seed: 2026, box: [[-8, -8, -8], [8, 8, 8]], radius: [0.25, 0.45], strength: 1 }
    material: foam
