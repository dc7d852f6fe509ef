# The Chmutov surface of degree 8: T8(x) + T8(y) + T8(z) = 0, with the Chebyshev polynomial
# T8(u) = 128u^8 - 256u^6 + 160u^4 - 32u^2 + 1, inside the cube [-1, 1]^3.
zeroset: 1
settings: { width: 320, height: 320 }
camera: { location: [2.6, 3.0, -4.2], look_at: [0, 0, 0], angle: 45 }
lights: [ { position: [-10, 12, -14] }, { position: [10, 4, -6], color: [0.4, 0.4, 0.4] } ]
background: [0.06, 0.06, 0.08]
objects:
  - name: Chmutov octic
    poly:
      degree: 8
      expression: "128*x^8 - 256*x^6 + 160*x^4 - 32*x^2 + 1 + 128*y^8 - 256*y^6 + 160*y^4 - 32*y^2 + 1 + 128*z^8 - 256*z^6 + 160*z^4 - 32*z^2 + 1"
    bounded_by: { box: { corner1: [-1, -1, -1], corner2: [1, 1, 1] } }
    material: { color: [0.95, 0.45, 0.35], phong: 0.5 }
