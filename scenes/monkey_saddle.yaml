# The monkey saddle z = x^3 - 3xy^2, as the cubic x^3 - 3xy^2 - z = 0 (y up after a rotation),
# intersected with a box.
zeroset: 1
camera: { location: [0, 3.5, -5], look_at: [0, 0, 0], angle: 45 }
lights: [ { position: [-6, 10, -8] }, { position: [6, 3, -6], color: [0.4, 0.4, 0.4] } ]
background: [0.08, 0.08, 0.1]
objects:
  - name: monkey saddle in a box
    intersection:
      - poly: { degree: 3, terms: { "x3": 1, "xy2": -3, "z": -1 } }
        transform: [ { rotate: [-90, 0, 0] } ]
      - box: { corner1: [-1.2, -1.2, -1.2], corner2: [1.2, 1.2, 1.2] }
    material: { color: [0.9, 0.6, 0.3], phong: 0.4 }
