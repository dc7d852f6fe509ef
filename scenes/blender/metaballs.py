"""A sample Blender scene for the zeroset engine: a metaball family with every element type on a
mesh floor, a camera and two lights. Build and render it headless:
  blender -b --factory-startup --python scenes/blender/metaballs.py -- metaballs.blend
  BLENDER_USER_SCRIPTS=/tmp/bl blender -b metaballs.blend --addons zeroset_blender -E ZEROSET \
      -o //metaballs_#### -F OPEN_EXR_MULTILAYER -f 1"""

import math
import sys

import bpy

argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
out = argv[0] if argv else "metaballs.blend"

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene


def quat(axis, degrees):
    h = math.radians(degrees) / 2
    n = math.sqrt(sum(a * a for a in axis))
    return (math.cos(h), *(math.sin(h) * a / n for a in axis))


def material(name, color, metallic=0.0, roughness=0.4):
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    bsdf = mat.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (*color, 1)
    bsdf.inputs["Metallic"].default_value = metallic
    bsdf.inputs["Roughness"].default_value = roughness
    return mat


mb = bpy.data.metaballs.new("Blobby")
mb.threshold = 0.6
body = bpy.data.objects.new("Blobby", mb)
scene.collection.objects.link(body)
mb.materials.append(material("Jade", (0.15, 0.6, 0.4), roughness=0.25))
for kind, co, radius, extra in (
        ("BALL", (0, 0, 1.2), 1.3, {}),
        ("CAPSULE", (1.3, 0, 0.9), 0.8, {"size_x": 0.7, "rotation": quat((0, 1, 0), -35)}),
        ("CAPSULE", (-1.3, 0, 0.9), 0.8, {"size_x": 0.7, "rotation": quat((0, 1, 0), 35)}),
        ("ELLIPSOID", (0, 0, 2.4), 0.9, {"size_x": 1.2, "size_y": 0.8, "size_z": 0.7}),
        ("BALL", (0, -0.7, 2.5), 0.5, {"use_negative": True, "stiffness": 4})):
    e = mb.elements.new(type=kind)
    e.co, e.radius = co, radius
    for k, v in extra.items():
        setattr(e, k, v)
mb2 = bpy.data.metaballs.new("Blobby.001")
feet = bpy.data.objects.new("Blobby.001", mb2)  # same family: one field with the body
scene.collection.objects.link(feet)
for x in (-0.8, 0.8):
    e = mb2.elements.new(type="CUBE")
    e.co, e.radius = (x, 0, 0.3), 0.5
    e.size_x, e.size_y, e.size_z = 0.35, 0.5, 0.1
e = mb2.elements.new(type="PLANE")
e.co, e.radius, e.size_x, e.size_y = (0, 0.9, 1.1), 0.5, 0.5, 0.4
e.rotation = quat((1, 0, 0), 70)

bpy.ops.mesh.primitive_plane_add(size=14, location=(0, 0, 0))
floor = bpy.context.active_object
floor.data.materials.append(material("Floor", (0.7, 0.68, 0.62), roughness=0.8))
bpy.ops.mesh.primitive_uv_sphere_add(radius=0.6, location=(2.6, 1.2, 0.6))
ball = bpy.context.active_object
bpy.ops.object.shade_smooth()
ball.data.materials.append(material("Gold", (0.9, 0.7, 0.3), metallic=1.0, roughness=0.3))

cam = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
scene.collection.objects.link(cam)
cam.location = (3.2, -8.5, 4.2)
cam.rotation_euler = (math.radians(70), 0, math.radians(20))
cam.data.lens = 45
scene.camera = cam
for name, loc, energy in (("Key", (5, -5, 8), 1400), ("Fill", (-6, -3, 4), 400)):
    lo = bpy.data.objects.new(name, bpy.data.lights.new(name, "POINT"))
    lo.data.energy = energy
    lo.data.shadow_soft_size = 0
    lo.location = loc
    scene.collection.objects.link(lo)
world = bpy.data.worlds.new("World")
world.use_nodes = True
world.node_tree.nodes["Background"].inputs["Color"].default_value = (0.08, 0.09, 0.12, 1)
scene.world = world
scene.render.resolution_x, scene.render.resolution_y = 640, 400
scene.render.engine = "CYCLES"
scene.view_settings.view_transform = "Standard"
bpy.context.view_layer.update()
bpy.ops.wm.save_as_mainfile(filepath=out)
