# A BlobTree (Wyvill, Guy & Galin 1999): a blended body (capsule + two points) united with a
# ring of points, minus a cube element that cuts a notch, intersected with nothing else.
# Nodes: blend sums fields, union takes the max, intersect the min, subtract keeps the first
# child outside the others. Blender's kernel; exported as an isosurface.
zeroset: 1
settings: { width: 400, height: 300 }
camera: { location: [0, 6, -9], look_at: [0, 0, 0], angle: 45 }
lights: [ { position: [-10, 15, -12] }, { position: [12, 4, -8], color: [0.3, 0.3, 0.35] } ]
background: [0.06, 0.06, 0.08]
materials:
  jade: { color: [0.35, 0.8, 0.55], phong: 0.6, phong_size: 50 }
objects:
  - name: tree
    blob_tree:
      kernel: blender
      threshold: 0.6
      root:
        subtract:
          - union:
              - blend:
                  - { segment: [[-1.5, 0, 0], [1.5, 0, 0]], radius: 1.3, strength: 2 }
                  - { point: [-1.7, 0.2, 0], radius: 1.6, strength: 2 }
                  - { point: [1.7, 0.2, 0], radius: 1.6, strength: 2 }
              - blend:
                  - { point: [0, 1.0, 0], radius: 1.2, strength: 2 }
                  - { point: [0, 1.6, 0], radius: 1.0, strength: 2 }
          - { cube: [0, 0.2, -1.1], size: [0.5, 0.5, 0.5], radius: 0.8, strength: 3 }
    material: jade
