# The Barth sextic (65 nodes), phi the golden ratio, inside a sphere of radius 1.8:
#   4 (phi^2 x^2 - y^2)(phi^2 y^2 - z^2)(phi^2 z^2 - x^2) - (1 + 2 phi)(x^2 + y^2 + z^2 - 1)^2 = 0
zeroset: 1
settings: { width: 320, height: 320 }
camera: { location: [0, 2.5, -6], look_at: [0, 0, 0], angle: 40 }
lights: [ { position: [-10, 12, -14] }, { position: [10, 4, -6], color: [0.4, 0.4, 0.4] } ]
background: [0.06, 0.06, 0.08]
objects:
  - name: Barth sextic
    poly:
      degree: 6
      expression: "4*(2.618033988749895*x^2 - y^2)*(2.618033988749895*y^2 - z^2)*(2.618033988749895*z^2 - x^2) - 4.23606797749979*(x^2 + y^2 + z^2 - 1)^2"
    bounded_by: { sphere: { center: [0, 0, 0], radius: 1.8 } }
    material: { color: [0.8, 0.75, 0.3], phong: 0.5 }
    transform: [ { rotate: [0, 20, 0] } ]
