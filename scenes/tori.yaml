# Ring, horn and spindle tori; the spindle shown with each choice of sheets: the outer sheet, the
# inner "lemon", and both (POV-Ray 3.7.0's plain torus draws both).
zeroset: 1
settings: { width: 400, height: 300 }
camera: { location: [0, 6, -10], look_at: [0, 0, 0], angle: 48 }
lights: [ { position: [-8, 14, -10] }, { position: [9, 5, -9], color: [0.35, 0.35, 0.4] } ]
background: [0.08, 0.08, 0.1]
materials:
  ring:  { color: [0.95, 0.7, 0.25], phong: 0.7, phong_size: 60 }
  horn:  { color: [0.3, 0.7, 0.95], phong: 0.7, phong_size: 60 }
  spin:  { color: [0.9, 0.35, 0.4], phong: 0.7, phong_size: 60 }
objects:
  - name: ring
    torus: { major: 1, minor: 0.35 }
    material: ring
    transform: [ { rotate: [-30, 0, 0] }, { translate: [-3, 0, 1.8] } ]
  - name: horn
    torus: { major: 0.8, minor: 0.8 }
    material: horn
    transform: [ { rotate: [-30, 0, 0] }, { translate: [0, 0, 1.8] } ]
  - name: spindle, both sheets, cut open
    difference:
      - torus: { major: 0.5, minor: 0.9, sheets: both }
      - box: { corner1: [-2, -2, -2], corner2: [2, 2, 0] }
    material: spin
    transform: [ { translate: [3, 0, 1.8] } ]
  - name: spindle, outer sheet
    torus: { major: 0.5, minor: 0.9, sheets: outer }
    material: spin
    transform: [ { translate: [-2, 0, -1.8] } ]
  - name: spindle, inner lemon
    torus: { major: 0.5, minor: 0.9, sheets: inner }
    material: horn
    transform: [ { scale: 1.6 }, { translate: [2, 0, -1.8] } ]
  - plane: { normal: [0, 1, 0], distance: -1.2 }
    material: { color: [0.6, 0.6, 0.6] }
