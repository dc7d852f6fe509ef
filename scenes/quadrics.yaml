# A gallery of quadrics: an ellipsoid from POV-Ray's ten coefficients, one from a 4x4 matrix, and the
# named infinite quadrics (cylinder, cone, paraboloid, hyperboloids of one and two sheets), each
# bounded by a box.
zeroset: 1
camera: { location: [0, 5, -11], look_at: [0, 0, 0], angle: 50 }
lights: [ { position: [-10, 15, -12] }, { position: [10, 6, -8], color: [0.4, 0.4, 0.4] } ]
background: [0.08, 0.08, 0.1]
materials:
  a: { color: [0.9, 0.4, 0.3], phong: 0.5 }
  b: { color: [0.3, 0.6, 0.9], phong: 0.5 }
  c: { color: [0.4, 0.85, 0.4], phong: 0.5 }
objects:
  - name: ellipsoid (coefficients)
    quadric: { coefficients: [1, 2, 4, 0, 0, 0, 0, 0, 0, -1] }
    material: a
    transform: [ { translate: [-3.5, 0, 2] } ]
  - name: ellipsoid (matrix, rotated)
    quadric: { matrix: [[1, 0.3, 0, 0], [0.3, 1, 0, 0], [0, 0, 2, 0], [0, 0, 0, -1]] }
    material: b
    transform: [ { translate: [0, 0, 2] } ]
  - name: cylinder
    cylinder: { radius: 0.6 }
    bounded_by: { box: { corner1: [-1, -1.2, -1], corner2: [1, 1.2, 1] } }
    material: c
    transform: [ { translate: [3.5, 0, 2] } ]
  - name: cone
    cone: { slope: 0.6 }
    bounded_by: { box: { corner1: [-1, -1.2, -1], corner2: [1, 1.2, 1] } }
    material: a
    transform: [ { translate: [-3.5, 0, -1.5] } ]
  - name: paraboloid
    paraboloid: { a: 1 }
    bounded_by: { box: { corner1: [-1.2, -0.1, -1.2], corner2: [1.2, 1.2, 1.2] } }
    material: b
    transform: [ { translate: [0, -0.6, -1.5] } ]
  - name: hyperboloid of one sheet
    hyperboloid: { a: 0.5, b: 1 }
    bounded_by: { box: { corner1: [-1.2, -1, -1.2], corner2: [1.2, 1, 1.2] } }
    material: c
    transform: [ { translate: [3.5, 0, -1.5] } ]
  - name: hyperboloid of two sheets
    hyperboloid2: { a: 0.5, b: 0.5 }
    bounded_by: { box: { corner1: [-1.2, -1.4, -1.2], corner2: [1.2, 1.4, 1.2] } }
    material: a
    transform: [ { scale: 0.7 }, { translate: [0, 0.6, 4.5] } ]
  - plane: { normal: [0, 1, 0], distance: -1.5 }
    material: { color: [0.6, 0.6, 0.6] }
