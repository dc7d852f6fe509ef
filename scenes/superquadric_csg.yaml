# The superquadric family under CSG with the earlier kinds: a superellipsoid minus a sphere, a
# supertorus cut by a box, a ratio-ellipsoid merged with a torus, an isosurface intersected with a
# quadric cylinder, and a Batman solid with a superellipsoid bite taken out.
zeroset: 1
settings: { width: 480, height: 320 }
camera: { location: [0, 4, -13], look_at: [0, 0, 0], angle: 46 }
lights: [ { position: [-10, 14, -14] }, { position: [10, 4, -10], color: [0.35, 0.35, 0.4] } ]
background: [0.08, 0.08, 0.1]
objects:
  - name: superellipsoid minus sphere
    difference:
      - superellipsoid: { e: 0.3, n: 0.3 }
      - sphere: { center: [0.6, 0.6, -0.6], radius: 0.9 }
    material: { color: [0.9, 0.5, 0.3], phong: 0.6 }
    transform: [ { rotate: [0, 30, 0] }, { translate: [-3.2, 1.3, 0] } ]
  - name: supertorus cut by a box
    intersection:
      - supertorus: { major: 1, minor: 0.45, e: 0.3, n: 1 }
      - box: [[-2, -1, -2], [2, 1, 0.3]]
    material: { color: [0.4, 0.8, 0.5], phong: 0.6 }
    transform: [ { rotate: [-40, 20, 0] }, { translate: [0, 1.3, 0] } ]
  - name: ratio-ellipsoid merged with a torus
    merge:
      - ratioquadric: { shape: ellipsoid, e: 0.4, n: 0.4, radii: [0.8, 0.8, 0.8] }
      - torus: { major: 1, minor: 0.2 }
    material: { color: [0.4, 0.6, 0.95], phong: 0.6 }
    transform: [ { rotate: [-30, 20, 0] }, { translate: [3.2, 1.3, 0] } ]
  - name: isosurface and a cylinder
    intersection:
      - isosurface:
          function: "sin(4*x) + sin(4*y) + sin(4*z) + 0.5"
          contained_by: [[-1, -1, -1], [1, 1, 1]]
      - cylinder: { radius: 0.9 }
    material: { color: [0.9, 0.8, 0.4], phong: 0.6 }
    transform: [ { rotate: [-20, 30, 0] }, { translate: [-2, -1.5, 0] } ]
  - name: batman with a bite
    difference:
      - batman: { depth: 1.5 }
      - superellipsoid: { e: 0.2, n: 0.2, radii: [1.2, 1.2, 1.2] }
        transform: [ { translate: [3, 2, -0.8] } ]
    material: { color: [0.85, 0.4, 0.65], phong: 0.6 }
    transform: [ { scale: 0.3 }, { rotate: [0, -20, 0] }, { translate: [2, -1.5, 0] } ]
