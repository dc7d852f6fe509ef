"""Builds the add-on test scene in a --factory-startup Blender: one metaball family of every
element type (two objects, one element negative, one rotated), a subdivided mesh with a modifier, a
perspective camera with shift, and a point, a sun, a spot and an area light. Run as
  blender -b --factory-startup --python build_scene.py -- OUT.blend [ortho]"""

import math
import sys

import bpy

argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
out = argv[0] if argv else "/tmp/zeroset-test.blend"
ortho = "ortho" in argv[1:]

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


ob, mb = metaball("Mball", (0, 0, 0), (0, 0, math.radians(15)))
mb.threshold = 0.6
e = mb.elements.new(type="BALL"); e.co = (0, 0, 0); e.radius = 1.2; e.stiffness = 2
e = mb.elements.new(type="CAPSULE"); e.co = (1.4, 0, 0.3); e.radius = 0.8; e.size_x = 0.6
e.rotation = (math.cos(0.4), 0, math.sin(0.4), 0)
e = mb.elements.new(type="ELLIPSOID"); e.co = (-1.3, 0.2, 0.4); e.radius = 0.9
e.size_x, e.size_y, e.size_z = 1.0, 0.6, 1.4
e = mb.elements.new(type="BALL"); e.co = (0, 0, 0.9); e.radius = 0.6; e.stiffness = 3
e.use_negative = True
ob2, mb2 = metaball("Mball.001", (0.2, 0.5, -1.2), (math.radians(20), 0, 0))
e = mb2.elements.new(type="PLANE"); e.co = (0, 0, 0); e.radius = 0.7; e.size_x = 0.8; e.size_y = 0.4
e = mb2.elements.new(type="CUBE"); e.co = (1.3, -0.6, 0.2); e.radius = 0.6
e.size_x, e.size_y, e.size_z = 0.3, 0.3, 0.5
e.rotation = (math.cos(0.3), 0.3, 0.2, math.sin(0.3))

bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=2, radius=0.7, location=(2.6, 1.5, -0.4))
ico = bpy.context.active_object
ico.name = "Ico"
subd = ico.modifiers.new("subd", "SUBSURF")
subd.levels = subd.render_levels = 1  # exports use viewport levels, F12 the render levels
bpy.ops.object.shade_smooth()
mat = bpy.data.materials.new("Red")
mat.use_nodes = True
bsdf = mat.node_tree.nodes["Principled BSDF"]
bsdf.inputs["Base Color"].default_value = (0.8, 0.1, 0.1, 1)
bsdf.inputs["Roughness"].default_value = 0.3
ico.data.materials.append(mat)

cam_data = bpy.data.cameras.new("Camera")
cam = bpy.data.objects.new("Camera", cam_data)
coll.objects.link(cam)
cam.location = (1.0, -9.0, 3.5)
cam.rotation_euler = (math.radians(72), 0, math.radians(6))
cam_data.lens = 40
cam_data.shift_x = 0.05
cam_data.shift_y = -0.03
if ortho:
    cam_data.type = "ORTHO"
    cam_data.ortho_scale = 8
scene.camera = cam

for kind, loc, energy in (("POINT", (4, -4, 6), 1000), ("SUN", (0, 0, 10), 2),
                          ("SPOT", (-5, -3, 4), 800), ("AREA", (0, -6, 6), 300)):
    ld = bpy.data.lights.new(kind.lower(), kind)
    ld.energy = energy
    lo = bpy.data.objects.new(kind.lower(), ld)
    lo.location = loc
    coll.objects.link(lo)

world = bpy.data.worlds.new("World")
world.use_nodes = True
world.node_tree.nodes["Background"].inputs["Color"].default_value = (0.05, 0.06, 0.08, 1)
scene.world = world

scene.render.resolution_x = 160
scene.render.resolution_y = 120
scene.render.resolution_percentage = 100
scene.view_settings.view_transform = "Standard"
scene.render.dither_intensity = 0
bpy.context.view_layer.update()
bpy.ops.wm.save_as_mainfile(filepath=out)
