# Triangle meshes: an octahedron with flat faces, the same with smooth per-vertex normals, and a
# mesh in a CSG difference (its inside test: crossings counted along +z). Inline vertices and
# triangles; `mesh: { file: model.ply }` reads PLY/OBJ/STL instead.
zeroset: 1
camera: { location: [0, 2.5, -9.5], look_at: [0, 0.7, 0], angle: 45 }
lights: [ { position: [-6, 9, -7] } ]
background: [0.1, 0.1, 0.15]
objects:
  - name: flat octahedron
    mesh:
      vertices: [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]
      triangles: [[0, 2, 4], [0, 5, 2], [0, 4, 3], [0, 3, 5], [1, 4, 2], [1, 2, 5], [1, 3, 4], [1, 5, 3]]
    material: { color: [0.9, 0.5, 0.1], phong: 0.5, phong_size: 40 }
    transform: [ { rotate: [0, 30, 0] }, { translate: [-2.2, 1, 0] } ]
  - name: smooth octahedron
    mesh:
      vertices: [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]
      triangles: [[0, 2, 4], [0, 5, 2], [0, 4, 3], [0, 3, 5], [1, 4, 2], [1, 2, 5], [1, 3, 4], [1, 5, 3]]
      normals: [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]
    material: { color: [0.2, 0.6, 0.9], phong: 0.6, phong_size: 60 }
    transform: [ { rotate: [0, 30, 0] }, { translate: [0, 1, 0] } ]
  - name: a box minus an octahedron
    difference:
      - box: [[-0.8, -0.8, -0.8], [0.8, 0.8, 0.8]]
      - mesh:
          vertices: [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]
          triangles: [[0, 2, 4], [0, 5, 2], [0, 4, 3], [0, 3, 5], [1, 4, 2], [1, 2, 5], [1, 3, 4], [1, 5, 3]]
    material: { color: [0.3, 0.8, 0.3], phong: 0.3 }
    transform: [ { rotate: [20, 40, 0] }, { translate: [2.2, 1, 0] } ]
  - plane: { normal: [0, 1, 0], distance: 0 }
    material: { color: [0.7, 0.7, 0.7] }
