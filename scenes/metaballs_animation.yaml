# A deformable model: three seconds of key-framed animation (72 frames at 24 fps). Two points
# approach, merge and part (linear and smooth interpolation), a third pulses in radius and
# strength, and the threshold rises at the end.
#   zeroset render scenes/metaballs_animation.yaml --frames 0..71 -o anim.png
#   POV-Ray, same frames: povray +Ianim.pov +KFI0 +KFF71 +KI0 +KF2.958333 (clock = frame / 24;
#   add +SF31 +EF31 for a subset: +KFI = +KFF gives clock NaN in POV-Ray 3.7)
zeroset: 1
settings: { width: 400, height: 300 }
camera: { location: [0, 5, -11], look_at: [0, 0, 0], angle: 45 }
lights: [ { position: [-10, 15, -12] }, { position: [12, 4, -8], color: [0.3, 0.3, 0.35] } ]
background: [0.06, 0.06, 0.08]
materials:
  wax: { color: [0.9, 0.5, 0.7], phong: 0.6, phong_size: 50 }
objects:
  - name: dancing blobs
    blob:
      kernel: pov
      threshold: 0.6
      components:
        - { point: [-3, 0, 0], radius: 2, strength: 2 }
        - { point: [3, 0, 0], radius: 2, strength: 2 }
        - { point: [0, 2, 0], radius: 1.5, strength: 1.5 }
      animate:
        - { component: 0, param: position, interpolation: smooth,
            keys: [[0, [-3, 0, 0]], [1.5, [-0.8, 0, 0]], [3, [-3, -0.5, 0]]] }
        - { component: 1, param: position, interpolation: linear,
            keys: [[0, [3, 0, 0]], [1.5, [0.8, 0, 0]], [3, [3, 0.5, 0]]] }
        - { component: 2, param: radius, interpolation: smooth, keys: [[0, 1.5], [1, 2.2], [2, 1.5]] }
        - { component: 2, param: strength, keys: [[0, 1.5], [3, 2.5]] }
        - { param: threshold, interpolation: smooth, keys: [[2, 0.6], [3, 0.8]] }
    material: wax
