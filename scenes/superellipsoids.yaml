# Superellipsoids <e, n> on a grid like POV-Ray's superel samples: e (x-y section) grows to the
# right, n (along the polar axis z, turned to point up) grows upwards. e, n < 1 are box-like, 1 is
# round, 2 is the octahedron, above 2 star-like (concave, gradient unbounded at the axes).
zeroset: 1
settings: { width: 400, height: 400 }
camera: { location: [0, 2, -22], look_at: [0, 0, 0], angle: 38 }
lights: [ { position: [-10, 12, -14] }, { position: [10, 3, -10], color: [0.35, 0.35, 0.4] } ]
background: [0.08, 0.08, 0.1]
objects:
  - name: e 0.1 n 0.1
    superellipsoid: { e: 0.1, n: 0.1 }
    material: { color: [0.3, 0.5, 0.9], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [-4.8, -4.8, 0] } ]
  - name: e 0.1 n 0.5
    superellipsoid: { e: 0.1, n: 0.5 }
    material: { color: [0.3, 0.6, 0.9], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [-4.8, -2.4, 0] } ]
  - name: e 0.1 n 1
    superellipsoid: { e: 0.1, n: 1 }
    material: { color: [0.3, 0.7, 0.9], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [-4.8, 0.0, 0] } ]
  - name: e 0.1 n 2
    superellipsoid: { e: 0.1, n: 2 }
    material: { color: [0.3, 0.8, 0.9], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [-4.8, 2.4, 0] } ]
  - name: e 0.1 n 3
    superellipsoid: { e: 0.1, n: 3 }
    material: { color: [0.3, 0.9, 0.9], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [-4.8, 4.8, 0] } ]
  - name: e 0.5 n 0.1
    superellipsoid: { e: 0.5, n: 0.1 }
    material: { color: [0.45, 0.5, 0.75], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [-2.4, -4.8, 0] } ]
  - name: e 0.5 n 0.5
    superellipsoid: { e: 0.5, n: 0.5 }
    material: { color: [0.45, 0.6, 0.75], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [-2.4, -2.4, 0] } ]
  - name: e 0.5 n 1
    superellipsoid: { e: 0.5, n: 1 }
    material: { color: [0.45, 0.7, 0.75], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [-2.4, 0.0, 0] } ]
  - name: e 0.5 n 2
    superellipsoid: { e: 0.5, n: 2 }
    material: { color: [0.45, 0.8, 0.75], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [-2.4, 2.4, 0] } ]
  - name: e 0.5 n 3
    superellipsoid: { e: 0.5, n: 3 }
    material: { color: [0.45, 0.9, 0.75], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [-2.4, 4.8, 0] } ]
  - name: e 1 n 0.1
    superellipsoid: { e: 1, n: 0.1 }
    material: { color: [0.6, 0.5, 0.6], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [0.0, -4.8, 0] } ]
  - name: e 1 n 0.5
    superellipsoid: { e: 1, n: 0.5 }
    material: { color: [0.6, 0.6, 0.6], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [0.0, -2.4, 0] } ]
  - name: e 1 n 1
    superellipsoid: { e: 1, n: 1 }
    material: { color: [0.6, 0.7, 0.6], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [0.0, 0.0, 0] } ]
  - name: e 1 n 2
    superellipsoid: { e: 1, n: 2 }
    material: { color: [0.6, 0.8, 0.6], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [0.0, 2.4, 0] } ]
  - name: e 1 n 3
    superellipsoid: { e: 1, n: 3 }
    material: { color: [0.6, 0.9, 0.6], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [0.0, 4.8, 0] } ]
  - name: e 2 n 0.1
    superellipsoid: { e: 2, n: 0.1 }
    material: { color: [0.75, 0.5, 0.45], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [2.4, -4.8, 0] } ]
  - name: e 2 n 0.5
    superellipsoid: { e: 2, n: 0.5 }
    material: { color: [0.75, 0.6, 0.45], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [2.4, -2.4, 0] } ]
  - name: e 2 n 1
    superellipsoid: { e: 2, n: 1 }
    material: { color: [0.75, 0.7, 0.45], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [2.4, 0.0, 0] } ]
  - name: e 2 n 2
    superellipsoid: { e: 2, n: 2 }
    material: { color: [0.75, 0.8, 0.45], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [2.4, 2.4, 0] } ]
  - name: e 2 n 3
    superellipsoid: { e: 2, n: 3 }
    material: { color: [0.75, 0.9, 0.45], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [2.4, 4.8, 0] } ]
  - name: e 3 n 0.1
    superellipsoid: { e: 3, n: 0.1 }
    material: { color: [0.9, 0.5, 0.3], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [4.8, -4.8, 0] } ]
  - name: e 3 n 0.5
    superellipsoid: { e: 3, n: 0.5 }
    material: { color: [0.9, 0.6, 0.3], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [4.8, -2.4, 0] } ]
  - name: e 3 n 1
    superellipsoid: { e: 3, n: 1 }
    material: { color: [0.9, 0.7, 0.3], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [4.8, 0.0, 0] } ]
  - name: e 3 n 2
    superellipsoid: { e: 3, n: 2 }
    material: { color: [0.9, 0.8, 0.3], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [4.8, 2.4, 0] } ]
  - name: e 3 n 3
    superellipsoid: { e: 3, n: 3 }
    material: { color: [0.9, 0.9, 0.3], phong: 0.5 }
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 30, 0] }, { rotate: [-20, 0, 0] }, { translate: [4.8, 4.8, 0] } ]
