# The Kummer quartic with mu = 1.3 (16 real nodes), clipped to a sphere of radius 2.5k (k = 1):
#   (x^2 + y^2 + z^2 - a k^2)^2 - b ((z - k)^2 - 2x^2)((z + k)^2 - 2y^2),  a = mu^2, b = (3a-1)/(3-a).
zeroset: 1
settings: { width: 320, height: 320 }
camera: { location: [0, 4, -8], look_at: [0, 0, 0], angle: 42 }
lights: [ { position: [-10, 12, -14] }, { position: [10, 4, -6], color: [0.4, 0.4, 0.4] } ]
background: [0.06, 0.06, 0.08]
objects:
  - name: Kummer
    poly:
      degree: 4
      expression: "(x^2 + y^2 + z^2 - 1.69)^2 - 3.1068702290076335*((z - 1)^2 - 2*x^2)*((z + 1)^2 - 2*y^2)"
    bounded_by: { sphere: { center: [0, 0, 0], radius: 2.5 } }
    material: { color: [0.35, 0.8, 0.55], phong: 0.5, phong_size: 40 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 25, 0] } ]
