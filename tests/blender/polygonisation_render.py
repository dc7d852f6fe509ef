"""Renders one metaball family three ways, for the polygonisation study (docs/blender.md,
"Blender's polygonisation against the exact surface"): with zeroset through the add-on's ZEROSET engine (the
exact surface), and with Cycles and Workbench on Blender's own polygonisation of it at each
render_resolution. Run as

  blender -b --factory-startup --python polygonisation_render.py -- OUT_DIR
      [--size W H] [--resolutions 0.4,0.2,...] [--engines cycles,workbench,zeroset]

with the zeroset executable on PATH. Writes into OUT_DIR:
  scene.json                 the native scene the add-on converts the depsgraph to (exact geometry)
  zeroset.exr                the ZEROSET engine's multilayer EXR
  cycles-R.exr, workbench-R.exr   Blender's renders at render_resolution R
  blender.json               per resolution: vertex and face count of the polygonised family, and
                             the wall time of each render

Pixel-centre sampling everywhere, so coverage is a yes/no per pixel and comparable with zeroset's
one ray through each pixel centre: Cycles takes 1 sample through a box filter 0.01 pixel wide
(its smallest), Workbench renders with anti-aliasing off (rasterisation samples pixel centres).
Film transparent, so alpha is coverage; view transform Standard and no dither (colour is not
compared, but this keeps the images honest to look at)."""

import json
import math
import os
import sys
import time

import bpy

argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
if not argv:
    raise SystemExit("usage: ... -- OUT_DIR [--size W H] [--resolutions a,b] [--engines e,f]")
out_dir = os.path.abspath(argv[0])
width, height = 200, 150
resolutions = [0.4, 0.2, 0.1, 0.05, 0.025]
engines = ["cycles", "workbench", "zeroset"]
i = 1
while i < len(argv):
    if argv[i] == "--size":
        width, height = int(argv[i + 1]), int(argv[i + 2])
        i += 3
    elif argv[i] == "--resolutions":
        resolutions = [float(v) for v in argv[i + 1].split(",")]
        i += 2
    elif argv[i] == "--engines":
        engines = argv[i + 1].split(",")
        i += 2
    else:
        raise SystemExit(f"unknown argument {argv[i]}")
os.makedirs(out_dir, exist_ok=True)

# The add-on, from this source tree: its folder on sys.path, then addon_utils.enable.
here = os.path.dirname(os.path.abspath(__file__))
addon_parent = os.path.join(here, "..", "..", "blender")
sys.path.append(os.path.abspath(addon_parent))
import addon_utils  # noqa: E402

# ---- The scene: one family of two metaball objects, six elements ----
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
coll = scene.collection


def metaball(name, location, rotation=(0, 0, 0)):
    mb = bpy.data.metaballs.new(name)
    ob = bpy.data.objects.new(name, mb)
    ob.location = location
    ob.rotation_euler = rotation
    coll.objects.link(ob)
    return ob, mb


basis, mb = metaball("Mball", (0, 0, 0), (0, 0, math.radians(10)))
mb.threshold = 0.6
e = mb.elements.new(type="BALL"); e.co = (0, 0, 0); e.radius = 1.3; e.stiffness = 2
e = mb.elements.new(type="CAPSULE"); e.co = (1.5, 0.1, 0.3); e.radius = 0.8; e.size_x = 0.6
e.rotation = (math.cos(0.35), 0, math.sin(0.35), 0)   # tilted 40 degrees about y
e = mb.elements.new(type="ELLIPSOID"); e.co = (-1.4, 0.2, 0.5); e.radius = 1.0
e.size_x, e.size_y, e.size_z = 1.0, 0.6, 1.4
# The negative ball carves a dimple into the front (the camera looks along +y).
e = mb.elements.new(type="BALL"); e.co = (0.1, -1.0, 0.4); e.radius = 0.8; e.stiffness = 3
e.use_negative = True
# A second member of the family: polygonised onto the basis, in the basis' frame.
member, mb2 = metaball("Mball.001", (0.3, 0.2, -1.0), (math.radians(15), 0, 0))
e = mb2.elements.new(type="CAPSULE"); e.co = (-0.4, 0, 0); e.radius = 0.7; e.size_x = 0.9
e.rotation = (math.cos(0.3), 0, 0, math.sin(0.3))      # turned 34 degrees about z
e = mb2.elements.new(type="BALL"); e.co = (1.2, -0.2, 1.5); e.radius = 0.75; e.stiffness = 2.5

cam_data = bpy.data.cameras.new("Camera")
cam = bpy.data.objects.new("Camera", cam_data)
coll.objects.link(cam)
cam.location = (0.4, -9.0, 2.8)
cam.rotation_euler = (math.radians(74), 0, math.radians(2))
cam_data.lens = 50
scene.camera = cam

light = bpy.data.lights.new("sun", "SUN")
light.energy = 3
lo = bpy.data.objects.new("sun", light)
lo.rotation_euler = (math.radians(40), math.radians(20), 0)
coll.objects.link(lo)
world = bpy.data.worlds.new("World")
world.use_nodes = True
world.node_tree.nodes["Background"].inputs["Color"].default_value = (0.05, 0.05, 0.05, 1)
scene.world = world

render = scene.render
render.resolution_x, render.resolution_y, render.resolution_percentage = width, height, 100
render.film_transparent = True
render.dither_intensity = 0
scene.view_settings.view_transform = "Standard"
render.image_settings.file_format = "OPEN_EXR_MULTILAYER"
render.image_settings.color_depth = "32"
render.image_settings.exr_codec = "ZIP"
render.use_file_extension = False
layer = scene.view_layers[0]
layer.use_pass_z = True
layer.use_pass_normal = True

scene.cycles.device = "CPU"
scene.cycles.samples = 1
scene.cycles.use_adaptive_sampling = False
scene.cycles.use_denoising = False
scene.cycles.pixel_filter_type = "BOX"
scene.cycles.filter_width = 0.01   # the smallest Blender allows: samples within 0.005 px of the centre
scene.cycles.seed = 0
scene.cycles.max_bounces = 0

scene.display.render_aa = "OFF"
scene.display.shading.show_object_outline = False
scene.display.shading.show_cavity = False
scene.display.shading.show_shadows = False

bpy.context.view_layer.update()


# ---- Vertex counts: a render-mode depsgraph is only handed to a RenderEngine ----
class CountEngine(bpy.types.RenderEngine):
    """Counts the polygonised family in the render depsgraph (the one that uses
    render_resolution) and renders nothing."""
    bl_idname = "ZS_POLY_COUNT"
    bl_label = "polygon count"
    counts = {}

    def render(self, depsgraph):
        for ob in depsgraph.objects:
            if ob.original.type != "META":
                continue
            mesh = ob.to_mesh()
            try:
                CountEngine.counts[ob.original.name] = (len(mesh.vertices), len(mesh.polygons))
            finally:
                ob.to_mesh_clear()


bpy.utils.register_class(CountEngine)


def render_to(engine, path):
    render.engine = engine
    render.filepath = path
    t0 = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    seconds = time.perf_counter() - t0
    if not os.path.isfile(path):
        raise SystemExit(f"{engine} wrote no image at {path}")
    return seconds


report = {"width": width, "height": height, "blender": bpy.app.version_string,
          "resolutions": []}
if "zeroset" in engines:
    if addon_utils.enable("zeroset_blender", default_set=True, persistent=True) is None:
        raise SystemExit("cannot enable the zeroset_blender add-on")
    from zeroset_blender import gather  # noqa: E402
    # The exact scene as the engine converts it, kept for the comparison's re-traces.
    doc, warnings = gather.native_scene(bpy.context.evaluated_depsgraph_get(), out_dir,
                                        width, height)
    for w in warnings:
        print("zeroset warning:", w)
    with open(os.path.join(out_dir, "scene.json"), "w") as f:
        json.dump(doc, f, indent=1)
    report["zeroset_seconds"] = render_to("ZEROSET", os.path.join(out_dir, "zeroset.exr"))

for res in resolutions:
    mb.render_resolution = res   # copied to the whole family
    render.engine = "ZS_POLY_COUNT"
    CountEngine.counts = {}
    bpy.ops.render.render()
    verts, faces = CountEngine.counts.get(basis.name, (0, 0))
    row = {"render_resolution": res, "vertices": verts, "faces": faces}
    if "cycles" in engines:
        row["cycles_seconds"] = render_to("CYCLES", os.path.join(out_dir, f"cycles-{res:g}.exr"))
    if "workbench" in engines:
        row["workbench_seconds"] = render_to(
            "BLENDER_WORKBENCH", os.path.join(out_dir, f"workbench-{res:g}.exr"))
    report["resolutions"].append(row)
    print(f"render_resolution {res:g}: {verts} vertices, {faces} faces", flush=True)

with open(os.path.join(out_dir, "blender.json"), "w") as f:
    json.dump(report, f, indent=1)
