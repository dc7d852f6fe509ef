"""An Image Texture on Base Color, at the UV map of a cube and a plane, rendered with Cycles
(direct light only) and with the zeroset engine; prints, as JSON on a RESULT line, the mean
absolute difference per pixel (over pixels both cover) relative to Cycles' mean. With
`flipped`, zeroset renders the image upside down: what the measure gives for a wrong mapping.
Run as
  blender -b --factory-startup --addons zeroset_blender --python texture_match.py -- OUT [flipped]
"""

import json
import math
import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cycles_match  # noqa: E402

argv = sys.argv[sys.argv.index("--") + 1:]
OUT = argv[0]
FLIPPED = "flipped" in argv[1:]
os.makedirs(OUT, exist_ok=True)

scene = cycles_match.empty_scene()

# An 8 x 4 image that is different in every cell: red grows to the right, green upwards, one
# blue corner at the bottom left.
W, H = 8, 4


def write_image(path, flip):
    img = bpy.data.images.new("Grid", W, H)
    px = []
    for y in range(H):
        row = H - 1 - y if flip else y
        for x in range(W):
            px += [x / (W - 1), row / (H - 1), 1.0 if (x, row) == (0, 0) else 0.1, 1.0]
    img.pixels = px
    img.filepath_raw = path
    img.file_format = "PNG"
    img.save()
    bpy.data.images.remove(img)


grid = os.path.join(OUT, "grid.png")
write_image(grid, False)
mat = bpy.data.materials.new("Textured")
mat.use_nodes = True
tree = mat.node_tree
tex = tree.nodes.new("ShaderNodeTexImage")
tex.image = bpy.data.images.load(grid)
tex.interpolation = "Closest"
bsdf = tree.nodes["Principled BSDF"]
bsdf.inputs["Specular"].default_value = 0.0  # no reflection: Cycles' direct light has none
tree.links.new(tex.outputs["Color"], bsdf.inputs["Base Color"])
bpy.ops.mesh.primitive_cube_add(size=2, location=(0, 0, 1), rotation=(0, 0, math.radians(30)))
bpy.context.active_object.data.materials.append(mat)
bpy.ops.mesh.primitive_plane_add(size=8)
bpy.context.active_object.data.materials.append(mat)
cam = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
scene.collection.objects.link(cam)
cam.location = (0, -9, 6)
cam.rotation_euler = (math.radians(58), 0, 0)
scene.camera = cam
sun = bpy.data.objects.new("Sun", bpy.data.lights.new("Sun", "SUN"))
scene.collection.objects.link(sun)
sun.data.energy = 3
sun.rotation_euler = (math.radians(30), math.radians(20), 0)
cycles_match.set_world(scene, (0.05, 0.05, 0.05))
cycles_match.direct_light_settings(scene, 200, 150, 64)

renders = {}
for engine in ("CYCLES", "ZEROSET"):
    if engine == "ZEROSET" and FLIPPED:
        write_image(grid, True)
        tex.image.reload()
    scene.render.engine = engine
    scene.render.filepath = os.path.join(OUT, engine.lower() + ".exr")
    bpy.ops.render.render(write_still=True)
    renders[engine] = cycles_match.pixels(scene.render.filepath)
c, z = renders["CYCLES"], renders["ZEROSET"]
diff = [0.0] * 3
mean = [0.0] * 3
n = 0
for i in range(0, len(c), 4):
    if c[i + 3] > 0.999 and z[i + 3] > 0.999:
        n += 1
        for k in range(3):
            diff[k] += abs(c[i + k] - z[i + k])
            mean[k] += c[i + k]
print("RESULT " + json.dumps({"pixels": n, "relative_difference": [d / m for d, m in
                                                                  zip(diff, mean)]}))
