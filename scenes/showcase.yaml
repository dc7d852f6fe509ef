# The showcase: zeroset's exact algebraic surfaces side by side on a mirror-ish floor.
# Rendered by `zeroset render` when no scene is given (the binary embeds this file).
zeroset: 1
settings: { width: 640, height: 360, antialias: 2 }
camera: { location: [0, 3.4, -10.5], look_at: [0, 0.5, 0], angle: 50 }
background: [0.05, 0.07, 0.12]
lights:
  - { position: [-8, 12, -10], color: [0.9, 0.9, 0.9] }
  - { position: [10, 8, -4], color: [0.4, 0.4, 0.45] }
materials:
  gold:   { color: [0.95, 0.7, 0.25], ambient: 0.12, diffuse: 0.65, phong: 0.8, phong_size: 60 }
  jade:   { color: [0.3, 0.8, 0.55], ambient: 0.12, diffuse: 0.7, phong: 0.5, phong_size: 40 }
  coral:  { color: [0.95, 0.45, 0.35], ambient: 0.12, diffuse: 0.7, specular: 0.4, roughness: 0.02 }
  ivory:  { color: [0.92, 0.9, 0.82], ambient: 0.12, diffuse: 0.7, phong: 0.4 }
  floor:  { color: [0.5, 0.52, 0.56], ambient: 0.1, diffuse: 0.6, reflection: 0.25 }
objects:
  - name: floor
    plane: { normal: [0, 1, 0], distance: -1 }
    material: floor
  - name: ring torus
    torus: { major: 1.0, minor: 0.35 }
    material: gold
    transform: [ { rotate: [-60, 0, 0] }, { translate: [-3.3, 0.3, 0.5] } ]
  - name: Kummer quartic, 16 nodes
    poly:
      expression: "(x^2 + y^2 + z^2 - 1.69)^2 - 3.1068702290076335*((z - 1)^2 - 2*x^2)*((z + 1)^2 - 2*y^2)"
    bounded_by: { sphere: { center: [0, 0, 0], radius: 2.2 } }
    material: jade
    transform: [ { scale: 0.55 }, { rotate: [0, 30, 0] }, { translate: [-1.1, 0.25, 0.2] } ]
  - name: Chmutov octic
    poly:
      expression: "128*x^8 - 256*x^6 + 160*x^4 - 32*x^2 + 1 + 128*y^8 - 256*y^6 + 160*y^4 - 32*y^2 + 1 + 128*z^8 - 256*z^6 + 160*z^4 - 32*z^2 + 1"
    bounded_by: { box: { corner1: [-1, -1, -1], corner2: [1, 1, 1] } }
    material: coral
    transform: [ { rotate: [20, 35, 0] }, { scale: 0.9 }, { translate: [1.2, 0.25, 0.4] } ]
  - name: carved sphere
    difference:
      - sphere: { center: [0, 0, 0], radius: 1 }
      - box: { corner1: [-0.6, -0.6, -2], corner2: [0.6, 0.6, 2] }
      - cylinder: { radius: 0.5 }
        transform: [ { rotate: [0, 0, 90] } ]
    material: ivory
    transform: [ { rotate: [-20, -30, 0] }, { translate: [3.4, 0.1, 0.6] } ]
