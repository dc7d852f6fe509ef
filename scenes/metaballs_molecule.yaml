# A molecule: benzene as a POV-Ray blob. Atoms are points (carbon larger than hydrogen), bonds are
# segments (POV-Ray cylinder components) of lower strength, so the bonds swell smoothly into the
# atoms. Exported as a POV-Ray blob (exact: the same field).
zeroset: 1
settings: { width: 400, height: 300 }
camera: { location: [0, 7.5, -5.5], look_at: [0, 0, 0], angle: 50 }
lights: [ { position: [-10, 15, -12] }, { position: [12, 4, -8], color: [0.3, 0.3, 0.35] } ]
background: [0.06, 0.06, 0.08]
materials:
  mol: { color: [0.55, 0.75, 0.95], phong: 0.7, phong_size: 60 }
objects:
  - name: benzene
    blob:
      kernel: pov
      threshold: 0.6
      components:
        - { point: [1.2124, 0.0000, 0.7000], radius: 1.1, strength: 1.4 }
        - { point: [0.0000, 0.0000, 1.4000], radius: 1.1, strength: 1.4 }
        - { point: [-1.2124, 0.0000, 0.7000], radius: 1.1, strength: 1.4 }
        - { point: [-1.2124, 0.0000, -0.7000], radius: 1.1, strength: 1.4 }
        - { point: [-0.0000, 0.0000, -1.4000], radius: 1.1, strength: 1.4 }
        - { point: [1.2124, 0.0000, -0.7000], radius: 1.1, strength: 1.4 }
        - { point: [2.1564, 0.0000, 1.2450], radius: 0.75, strength: 1.2 }
        - { point: [0.0000, 0.0000, 2.4900], radius: 0.75, strength: 1.2 }
        - { point: [-2.1564, 0.0000, 1.2450], radius: 0.75, strength: 1.2 }
        - { point: [-2.1564, 0.0000, -1.2450], radius: 0.75, strength: 1.2 }
        - { point: [-0.0000, 0.0000, -2.4900], radius: 0.75, strength: 1.2 }
        - { point: [2.1564, 0.0000, -1.2450], radius: 0.75, strength: 1.2 }
        - { segment: [[1.2124, 0.0000, 0.7000], [0.0000, 0.0000, 1.4000]], radius: 0.55, strength: 1.2 }
        - { segment: [[1.2124, 0.0000, 0.7000], [2.1564, 0.0000, 1.2450]], radius: 0.45, strength: 0.9 }
        - { segment: [[0.0000, 0.0000, 1.4000], [-1.2124, 0.0000, 0.7000]], radius: 0.55, strength: 0.9 }
        - { segment: [[0.0000, 0.0000, 1.4000], [0.0000, 0.0000, 2.4900]], radius: 0.45, strength: 0.9 }
        - { segment: [[-1.2124, 0.0000, 0.7000], [-1.2124, 0.0000, -0.7000]], radius: 0.55, strength: 1.2 }
        - { segment: [[-1.2124, 0.0000, 0.7000], [-2.1564, 0.0000, 1.2450]], radius: 0.45, strength: 0.9 }
        - { segment: [[-1.2124, 0.0000, -0.7000], [-0.0000, 0.0000, -1.4000]], radius: 0.55, strength: 0.9 }
        - { segment: [[-1.2124, 0.0000, -0.7000], [-2.1564, 0.0000, -1.2450]], radius: 0.45, strength: 0.9 }
        - { segment: [[-0.0000, 0.0000, -1.4000], [1.2124, 0.0000, -0.7000]], radius: 0.55, strength: 1.2 }
        - { segment: [[-0.0000, 0.0000, -1.4000], [-0.0000, 0.0000, -2.4900]], radius: 0.45, strength: 0.9 }
        - { segment: [[1.2124, 0.0000, -0.7000], [1.2124, 0.0000, 0.7000]], radius: 0.55, strength: 0.9 }
        - { segment: [[1.2124, 0.0000, -0.7000], [2.1564, 0.0000, -1.2450]], radius: 0.45, strength: 0.9 }
    material: mol
