# The simplest scene: a sphere resting on a plane, one light, hard shadows.
zeroset: 1
camera: { location: [0, 1.5, -5], look_at: [0, 0.5, 0], angle: 45 }
lights: [ { position: [-5, 8, -6] } ]
background: [0.1, 0.1, 0.15]
objects:
  - sphere: { center: [0, 1, 0], radius: 1 }
    material: { color: [0.8, 0.2, 0.2], phong: 0.6, phong_size: 50 }
  - plane: { normal: [0, 1, 0], distance: 0 }
    material: { color: [0.7, 0.7, 0.7] }
