# Supertori (shapes.inc's Supertorus: ring in the x-z plane), ring exponent e growing to the
# right, tube exponent n growing upwards. Exponents up to 2 keep |grad F| bounded, so the POV-Ray
# export's computed max_gradient is safe.
zeroset: 1
settings: { width: 400, height: 400 }
camera: { location: [0, 2, -17], look_at: [0, 0, 0], angle: 40 }
lights: [ { position: [-10, 14, -14] }, { position: [10, 4, -10], color: [0.35, 0.35, 0.4] } ]
background: [0.08, 0.08, 0.1]
objects:
  - name: e 0.1 n 0.1
    supertorus: { major: 1, minor: 0.4, e: 0.1, n: 0.1 }
    material: { color: [0.9, 0.5, 0.3], phong: 0.5 }
    transform: [ { rotate: [-55, 0, 0] }, { rotate: [0, 20, 0] }, { translate: [-4.35, -3.9000000000000004, 0] } ]
  - name: e 0.1 n 0.5
    supertorus: { major: 1, minor: 0.4, e: 0.1, n: 0.5 }
    material: { color: [0.9, 0.6, 0.3], phong: 0.5 }
    transform: [ { rotate: [-55, 0, 0] }, { rotate: [0, 20, 0] }, { translate: [-4.35, -1.3, 0] } ]
  - name: e 0.1 n 1
    supertorus: { major: 1, minor: 0.4, e: 0.1, n: 1 }
    material: { color: [0.9, 0.7, 0.3], phong: 0.5 }
    transform: [ { rotate: [-55, 0, 0] }, { rotate: [0, 20, 0] }, { translate: [-4.35, 1.3, 0] } ]
  - name: e 0.1 n 2
    supertorus: { major: 1, minor: 0.4, e: 0.1, n: 2 }
    material: { color: [0.9, 0.8, 0.3], phong: 0.5 }
    transform: [ { rotate: [-55, 0, 0] }, { rotate: [0, 20, 0] }, { translate: [-4.35, 3.9000000000000004, 0] } ]
  - name: e 0.5 n 0.1
    supertorus: { major: 1, minor: 0.4, e: 0.5, n: 0.1 }
    material: { color: [0.75, 0.5, 0.45], phong: 0.5 }
    transform: [ { rotate: [-55, 0, 0] }, { rotate: [0, 20, 0] }, { translate: [-1.45, -3.9000000000000004, 0] } ]
  - name: e 0.5 n 0.5
    supertorus: { major: 1, minor: 0.4, e: 0.5, n: 0.5 }
    material: { color: [0.75, 0.6, 0.45], phong: 0.5 }
    transform: [ { rotate: [-55, 0, 0] }, { rotate: [0, 20, 0] }, { translate: [-1.45, -1.3, 0] } ]
  - name: e 0.5 n 1
    supertorus: { major: 1, minor: 0.4, e: 0.5, n: 1 }
    material: { color: [0.75, 0.7, 0.45], phong: 0.5 }
    transform: [ { rotate: [-55, 0, 0] }, { rotate: [0, 20, 0] }, { translate: [-1.45, 1.3, 0] } ]
  - name: e 0.5 n 2
    supertorus: { major: 1, minor: 0.4, e: 0.5, n: 2 }
    material: { color: [0.75, 0.8, 0.45], phong: 0.5 }
    transform: [ { rotate: [-55, 0, 0] }, { rotate: [0, 20, 0] }, { translate: [-1.45, 3.9000000000000004, 0] } ]
  - name: e 1 n 0.1
    supertorus: { major: 1, minor: 0.4, e: 1, n: 0.1 }
    material: { color: [0.6, 0.5, 0.6], phong: 0.5 }
    transform: [ { rotate: [-55, 0, 0] }, { rotate: [0, 20, 0] }, { translate: [1.45, -3.9000000000000004, 0] } ]
  - name: e 1 n 0.5
    supertorus: { major: 1, minor: 0.4, e: 1, n: 0.5 }
    material: { color: [0.6, 0.6, 0.6], phong: 0.5 }
    transform: [ { rotate: [-55, 0, 0] }, { rotate: [0, 20, 0] }, { translate: [1.45, -1.3, 0] } ]
  - name: e 1 n 1
    supertorus: { major: 1, minor: 0.4, e: 1, n: 1 }
    material: { color: [0.6, 0.7, 0.6], phong: 0.5 }
    transform: [ { rotate: [-55, 0, 0] }, { rotate: [0, 20, 0] }, { translate: [1.45, 1.3, 0] } ]
  - name: e 1 n 2
    supertorus: { major: 1, minor: 0.4, e: 1, n: 2 }
    material: { color: [0.6, 0.8, 0.6], phong: 0.5 }
    transform: [ { rotate: [-55, 0, 0] }, { rotate: [0, 20, 0] }, { translate: [1.45, 3.9000000000000004, 0] } ]
  - name: e 2 n 0.1
    supertorus: { major: 1, minor: 0.4, e: 2, n: 0.1 }
    material: { color: [0.45, 0.5, 0.75], phong: 0.5 }
    transform: [ { rotate: [-55, 0, 0] }, { rotate: [0, 20, 0] }, { translate: [4.35, -3.9000000000000004, 0] } ]
  - name: e 2 n 0.5
    supertorus: { major: 1, minor: 0.4, e: 2, n: 0.5 }
    material: { color: [0.45, 0.6, 0.75], phong: 0.5 }
    transform: [ { rotate: [-55, 0, 0] }, { rotate: [0, 20, 0] }, { translate: [4.35, -1.3, 0] } ]
  - name: e 2 n 1
    supertorus: { major: 1, minor: 0.4, e: 2, n: 1 }
    material: { color: [0.45, 0.7, 0.75], phong: 0.5 }
    transform: [ { rotate: [-55, 0, 0] }, { rotate: [0, 20, 0] }, { translate: [4.35, 1.3, 0] } ]
  - name: e 2 n 2
    supertorus: { major: 1, minor: 0.4, e: 2, n: 2 }
    material: { color: [0.45, 0.8, 0.75], phong: 0.5 }
    transform: [ { rotate: [-55, 0, 0] }, { rotate: [0, 20, 0] }, { translate: [4.35, 3.9000000000000004, 0] } ]
