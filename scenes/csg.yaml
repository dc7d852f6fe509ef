# CSG mixing the families: a torus merged with a cylinder, a sphere minus a quartic, and a box
# intersected with an ellipsoidal quadric.
zeroset: 1
settings: { width: 400, height: 300 }
camera: { location: [0, 4, -9], look_at: [0, 0.3, 0], angle: 50 }
lights: [ { position: [-8, 12, -10] }, { position: [9, 6, -6], color: [0.4, 0.4, 0.4] } ]
background: [0.08, 0.08, 0.1]
materials:
  red:  { color: [0.9, 0.3, 0.3], phong: 0.6 }
  blue: { color: [0.3, 0.5, 0.95], phong: 0.6 }
  gold: { color: [0.95, 0.75, 0.3], phong: 0.6 }
objects:
  - name: torus merged with a capped cylinder
    merge:
      - torus: { major: 1, minor: 0.3 }
      - cylinder: { radius: 0.25 }
        clipped_by: { box: { corner1: [-2, -1.5, -2], corner2: [2, 1.5, 2] } }
        transform: [ { rotate: [0, 0, 90] } ]
    material: red
    transform: [ { rotate: [-40, 0, 0] }, { translate: [-3, 0.3, 0] } ]
  - name: sphere minus a Kummer quartic
    difference:
      - sphere: { radius: 1.1 }
      - poly:
          expression: "(x^2 + y^2 + z^2 - 1.69)^2 - 3.1068702290076335*((z - 1)^2 - 2*x^2)*((z + 1)^2 - 2*y^2)"
        bounded_by: { sphere: { radius: 2.5 } }
        transform: [ { scale: 0.5 } ]
    material: blue
    transform: [ { rotate: [0, 30, 0] }, { translate: [0, 0.3, 0] } ]
  - name: box intersected with an ellipsoid
    intersection:
      - box: { corner1: [-0.8, -0.8, -0.8], corner2: [0.8, 0.8, 0.8] }
      - quadric: { coefficients: [1, 1, 1, 0, 0, 0, 0, 0, 0, -1.0] }
    material: gold
    transform: [ { rotate: [20, 40, 0] }, { translate: [3, 0.3, 0] } ]
  - plane: { normal: [0, 1, 0], distance: -1.2 }
    material: { color: [0.6, 0.6, 0.6] }
