# Superquadrics (left of each pair) and ratioquadrics (right) with matched parameters: the
# pseudo-power p = 1/(2^e - 1) puts the ratioquadric's diagonal point where the superquadric's is.
# Top row: superellipsoid / ratio-ellipsoid; bottom row: supertorus / ratio-toroid. The
# ratioquadrics are polynomial (degree 6 and 12) and use Laguerre's method.
zeroset: 1
settings: { width: 480, height: 320 }
camera: { location: [0, 1.5, -16], look_at: [0, 0, 0], angle: 48 }
lights: [ { position: [-10, 14, -14] }, { position: [10, 4, -10], color: [0.35, 0.35, 0.4] } ]
background: [0.08, 0.08, 0.1]
materials:
  sq: { color: [0.9, 0.6, 0.3], phong: 0.6 }
  rq: { color: [0.35, 0.65, 0.95], phong: 0.6 }
objects:
  - name: superellipsoid 0.3 0.3
    superellipsoid: { e: 0.3, n: 0.3 }
    material: sq
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 35, 0] }, { rotate: [-25, 0, 0] }, { translate: [-5.3, 1.5, 0] } ]
  - name: ratio-ellipsoid 0.3 0.3
    ratioquadric: { shape: ellipsoid, e: 0.3, n: 0.3 }
    solver: laguerre
    material: rq
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 35, 0] }, { rotate: [-25, 0, 0] }, { translate: [-3.1, 1.5, 0] } ]
  - name: superellipsoid 1 0.5
    superellipsoid: { e: 1, n: 0.5 }
    material: sq
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 35, 0] }, { rotate: [-25, 0, 0] }, { translate: [-1.1, 1.5, 0] } ]
  - name: ratio-ellipsoid 1 0.5
    ratioquadric: { shape: ellipsoid, e: 1, n: 0.5 }
    solver: laguerre
    material: rq
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 35, 0] }, { rotate: [-25, 0, 0] }, { translate: [1.1, 1.5, 0] } ]
  - name: superellipsoid 2.5 1.5
    superellipsoid: { e: 2.5, n: 1.5 }
    material: sq
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 35, 0] }, { rotate: [-25, 0, 0] }, { translate: [3.1, 1.5, 0] } ]
  - name: ratio-ellipsoid 2.5 1.5
    ratioquadric: { shape: ellipsoid, e: 2.5, n: 1.5 }
    solver: laguerre
    material: rq
    transform: [ { rotate: [-90, 0, 0] }, { rotate: [0, 35, 0] }, { rotate: [-25, 0, 0] }, { translate: [5.3, 1.5, 0] } ]
  - name: supertorus 0.3 0.3
    supertorus: { major: 0.8, minor: 0.35, e: 0.3, n: 0.3 }
    material: sq
    transform: [ { rotate: [-50, 0, 0] }, { translate: [-5.3, -1.6, 0] } ]
  - name: ratio-toroid 0.3 0.3
    ratioquadric: { shape: toroid, major: 0.8, minor: 0.35, e: 0.3, n: 0.3 }
    solver: laguerre
    material: rq
    transform: [ { rotate: [-50, 0, 0] }, { translate: [-3.1, -1.6, 0] } ]
  - name: supertorus 1 0.5
    supertorus: { major: 0.8, minor: 0.35, e: 1, n: 0.5 }
    material: sq
    transform: [ { rotate: [-50, 0, 0] }, { translate: [-1.1, -1.6, 0] } ]
  - name: ratio-toroid 1 0.5
    ratioquadric: { shape: toroid, major: 0.8, minor: 0.35, e: 1, n: 0.5 }
    solver: laguerre
    material: rq
    transform: [ { rotate: [-50, 0, 0] }, { translate: [1.1, -1.6, 0] } ]
  - name: supertorus 1.5 1.5
    supertorus: { major: 0.8, minor: 0.35, e: 1.5, n: 1.5 }
    material: sq
    transform: [ { rotate: [-50, 0, 0] }, { translate: [3.1, -1.6, 0] } ]
  - name: ratio-toroid 1.5 1.5
    ratioquadric: { shape: toroid, major: 0.8, minor: 0.35, e: 1.5, n: 1.5 }
    solver: laguerre
    material: rq
    transform: [ { rotate: [-50, 0, 0] }, { translate: [5.3, -1.6, 0] } ]
