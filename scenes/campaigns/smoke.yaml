# A small validation campaign (docs/commands.md, "campaign"): two scenes compared with POV-Ray, four frames
# of an animation, and the render bench of one scene. Paths are relative to this file.
#   zeroset campaign scenes/campaigns/smoke.yaml -o smoke.out            # here, one after another
#   zeroset campaign scenes/campaigns/smoke.yaml -o smoke.out --slurm --max-parallel 2   # on Slurm
# (without -o the results go beside this file, in smoke.out/)
campaign: smoke
tasks:
  - kind: compare
    scenes: [../tori.yaml, ../quadrics.yaml]
    sizes: [160x120]
  - kind: render
    scenes: [../metaballs_animation.yaml]
    sizes: [160x120]
    frames: 0..3
  - kind: bench
    scenes: [../sphere_plane.yaml]
    sizes: [160x120]
