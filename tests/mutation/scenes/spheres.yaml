# Mutation tests (tests/mutation): two spheres, a box and a floor seen from above and to the side,
# so that the middle column crosses edges at several depths and the spheres' normals point in
# every direction.
zeroset: 1
camera: { location: [2.5, 3, -6], look_at: [0, 0.8, 0], angle: 45 }
lights: [ { position: [-5, 8, -6] } ]
background: [0.1, 0.1, 0.15]
objects:
  - sphere: { center: [-0.6, 1, 0], radius: 1 }
    material: { color: [0.8, 0.2, 0.2], phong: 0.6, phong_size: 50 }
  - sphere: { center: [1.2, 0.5, -0.8], radius: 0.5 }
    material: { color: [0.2, 0.6, 0.9] }
  - box: { corner1: [0.4, 0, 0.6], corner2: [1.8, 1.6, 1.6] }
    material: { color: [0.8, 0.8, 0.3] }
  - plane: { normal: [0, 1, 0], distance: 0 }
    material: { color: [0.7, 0.7, 0.7] }
