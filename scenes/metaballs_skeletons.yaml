# Skeletons with exact distances: a capsule (segment), a triangle, an ellipsoid (rotated), and
# Blender's plane and cube elements (clamped frame coordinates), all with Blender's kernel.
zeroset: 1
settings: { width: 480, height: 320 }
camera: { location: [0, 8, -13], look_at: [0, 0, 0.5], angle: 45 }
lights: [ { position: [-10, 15, -12] }, { position: [12, 4, -8], color: [0.3, 0.3, 0.35] } ]
background: [0.06, 0.06, 0.08]
materials:
  a: { color: [0.95, 0.6, 0.25], phong: 0.6, phong_size: 50 }
  b: { color: [0.35, 0.7, 0.9], phong: 0.6, phong_size: 50 }
objects:
  - name: capsule
    blob:
      kernel: blender
      components: [ { segment: [[-1, -0.3, 0], [1, 0.3, 0]], radius: 1.2, strength: 2 } ]
    material: a
    transform: [ { translate: [-4, 0, 2.5] } ]
  - name: triangle
    blob:
      kernel: blender
      components: [ { triangle: [[-1.2, 0, -0.8], [1.2, 0, -0.8], [0, 0.6, 1.2]], radius: 0.9, strength: 2 } ]
    material: b
    transform: [ { translate: [0, 0, 2.5] } ]
  - name: ellipsoid
    blob:
      kernel: blender
      components: [ { ellipsoid: [0, 0, 0], size: [1.6, 0.7, 0.9], rotate: [0, 30, 20], radius: 2, strength: 2 } ]
    material: a
    transform: [ { translate: [4, 0, 2.5] } ]
  - name: plane element
    blob:
      kernel: blender
      components: [ { plane: [0, 0, 0], size: [1, 0.6], rotate: [-60, 20, 0], radius: 1, strength: 2 } ]
    material: b
    transform: [ { translate: [-2.2, 0, -1.5] } ]
  - name: cube element
    blob:
      kernel: blender
      components: [ { cube: [0, 0, 0], size: [0.7, 0.5, 0.6], rotate: [20, 35, 0], radius: 0.9, strength: 2 } ]
    material: a
    transform: [ { translate: [2.2, 0, -1.5] } ]
