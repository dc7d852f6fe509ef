# General isosurfaces from expressions, intersected by interval arithmetic (no max_gradient).
# The quartic is detected as a polynomial and takes the polynomial path. The steep sphere needs
# max_gradient ~32 in POV-Ray (the default 1.1 leaves it invisible); the export computes it.
zeroset: 1
settings: { width: 480, height: 320 }
camera: { location: [0, 3, -12], look_at: [0, 0, 0], angle: 46 }
lights: [ { position: [-10, 14, -14] }, { position: [10, 4, -10], color: [0.35, 0.35, 0.4] } ]
background: [0.08, 0.08, 0.1]
objects:
  - name: gyroid
    isosurface:
      function: "sin(3*x)*cos(3*y) + sin(3*y)*cos(3*z) + sin(3*z)*cos(3*x)"
      contained_by: [[-1,-1,-1],[1,1,1]]
    material: { color: [0.9, 0.55, 0.3], phong: 0.5 }
    transform: [ { rotate: [-20, 30, 0] }, { translate: [-3.2, 1.4, 0] } ]
  - name: quartic (polynomial path)
    isosurface:
      function: "x^4 + y^4 + z^4 - (x^2 + y^2 + z^2) + 0.2"
      contained_by: [[-1.2,-1.2,-1.2],[1.2,1.2,1.2]]
    material: { color: [0.4, 0.8, 0.5], phong: 0.5 }
    transform: [ { rotate: [-20, 30, 0] }, { translate: [0.0, 1.4, 0] } ]
  - name: two blobs
    isosurface:
      function: "0.5 - exp(-4*((x - 0.45)^2 + y^2 + z^2)) - exp(-4*((x + 0.45)^2 + y^2 + z^2))"
      contained_by: [[-1.5,-1,-1],[1.5,1,1]]
    material: { color: [0.5, 0.6, 0.95], phong: 0.5 }
    transform: [ { rotate: [-20, 30, 0] }, { translate: [3.2, 1.4, 0] } ]
  - name: octahedron minus sphere
    isosurface:
      function: "max(abs(x) + abs(y) + abs(z) - 1.2, 0.85 - sqrt(x*x + y*y + z*z))"
      contained_by: [[-1.3,-1.3,-1.3],[1.3,1.3,1.3]]
    material: { color: [0.95, 0.8, 0.35], phong: 0.5 }
    transform: [ { rotate: [-20, 30, 0] }, { translate: [-3.2, -1.4, 0] } ]
  - name: select capsule
    isosurface:
      function: "select(y, x*x + z*z + y*y - 0.3, select(y - 0.8, x*x + z*z - 0.3, x*x + z*z + (y - 0.8)^2 - 0.3))"
      contained_by: [[-0.7,-0.7,-0.7],[0.7,1.6,0.7]]
    material: { color: [0.85, 0.4, 0.6], phong: 0.5 }
    transform: [ { rotate: [-20, 30, 0] }, { translate: [0.0, -1.4, 0] } ]
  - name: steep sphere
    isosurface:
      function: "20*(x*x + y*y + z*z - 0.64)"
      contained_by: [[-1,-1,-1],[1,1,1]]
    material: { color: [0.6, 0.9, 0.9], phong: 0.5 }
    transform: [ { rotate: [-20, 30, 0] }, { translate: [3.2, -1.4, 0] } ]
