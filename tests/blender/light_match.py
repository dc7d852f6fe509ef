"""Renders one diffuse scene per Blender light type with Cycles (direct light only) and with the
zeroset engine, and prints the mean colour of the covered pixels, as JSON on a RESULT line.
Blender's default material (Principled BSDF: specular 0.5, roughness 0.5) on a floor and a
sphere, a black world, each light aimed at the sphere. Run as
  blender -b --factory-startup --addons zeroset_blender --python light_match.py -- OUT [SAMPLES]
"""

import json
import math
import os
import sys

import bpy
import mathutils

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cycles_match  # noqa: E402

argv = sys.argv[sys.argv.index("--") + 1:]
OUT = argv[0]
SAMPLES = int(argv[1]) if len(argv) > 1 else 128
os.makedirs(OUT, exist_ok=True)

# (name, type, location, energy, colour, settings)
CASES = [
    ("point", "POINT", (3, -3, 5), 1000, (1.0, 0.9, 0.8), {"shadow_soft_size": 0.25}),
    ("point-sharp", "POINT", (3, -3, 5), 1000, (1.0, 1.0, 1.0), {"shadow_soft_size": 0.0}),
    ("spot", "SPOT", (-3, -3, 6), 1000, (0.8, 0.9, 1.0),
     {"shadow_soft_size": 0.25, "spot_size": math.radians(45), "spot_blend": 0.15}),
    ("sun", "SUN", (2, -3, 6), 3, (1.0, 0.95, 0.9), {}),
    ("sun-wide", "SUN", (2, -3, 6), 3, (1.0, 1.0, 1.0), {"angle": math.radians(10)}),
    ("area-square", "AREA", (0, -4, 5), 500, (1.0, 1.0, 1.0), {"shape": "SQUARE", "size": 2}),
    ("area-rectangle", "AREA", (0, -4, 5), 500, (0.9, 1.0, 0.9),
     {"shape": "RECTANGLE", "size": 3, "size_y": 1}),
    ("area-disk", "AREA", (0, -4, 5), 500, (1.0, 1.0, 1.0), {"shape": "DISK", "size": 2}),
    ("area-ellipse", "AREA", (0, -4, 5), 500, (1.0, 0.9, 0.9),
     {"shape": "ELLIPSE", "size": 3, "size_y": 1}),
]


def build(case):
    name, kind, loc, energy, colour, settings = case
    scene = cycles_match.empty_scene()
    mat = bpy.data.materials.new("Default")
    mat.use_nodes = True  # the Principled BSDF at Blender's defaults
    bpy.ops.mesh.primitive_plane_add(size=30)
    bpy.context.active_object.data.materials.append(mat)
    bpy.ops.mesh.primitive_uv_sphere_add(segments=64, ring_count=32, radius=1, location=(0, 0, 1))
    bpy.ops.object.shade_smooth()
    bpy.context.active_object.data.materials.append(mat)
    cam = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    scene.collection.objects.link(cam)
    cam.location = (0, -11, 8)
    cam.rotation_euler = (math.radians(55), 0, 0)
    cam.data.lens = 35
    scene.camera = cam
    data = bpy.data.lights.new(name, kind)
    data.energy, data.color = energy, colour
    for key, value in settings.items():
        setattr(data, key, value)
    light = bpy.data.objects.new(name, data)
    scene.collection.objects.link(light)
    light.location = loc
    light.rotation_euler = (-mathutils.Vector(loc)).to_track_quat("-Z", "Y").to_euler()
    cycles_match.set_world(scene, (0, 0, 0))
    cycles_match.direct_light_settings(scene, 160, 120, SAMPLES)
    return scene


def covered_mean(path):
    """Mean linear RGB over pixels with alpha 1 (both renderers' coverage), and their count."""
    p = cycles_match.pixels(path)
    total, n = [0.0, 0.0, 0.0], 0
    for i in range(0, len(p), 4):
        if p[i + 3] > 0.999:
            n += 1
            for k in range(3):
                total[k] += p[i + k]
    return [t / max(n, 1) for t in total], n


results = {}
for case in CASES:
    scene = build(case)
    row = {}
    for engine in ("CYCLES", "ZEROSET"):
        scene.render.engine = engine
        scene.render.filepath = os.path.join(OUT, f"{case[0]}-{engine.lower()}.exr")
        bpy.ops.render.render(write_still=True)
        row[engine.lower()], row[engine.lower() + "_pixels"] = covered_mean(scene.render.filepath)
    results[case[0]] = row
print("RESULT " + json.dumps(results))
