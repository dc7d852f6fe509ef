"""What the Cycles comparisons (light_match.py, texture_match.py) share: an empty scene with the
add-on enabled, a world of one colour, render settings under which Cycles draws direct light
only (zeroset has no global illumination) into linear EXR with a transparent film, and a
reader for the rendered pixels.
"""

import addon_utils
import bpy


def empty_scene():
    """A factory-settings scene with no objects and the zeroset add-on enabled."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    addon_utils.enable("zeroset_blender")  # factory settings disable the add-ons
    return bpy.context.scene


def set_world(scene, colour):
    """A node world whose Background is `colour` (linear RGB)."""
    world = bpy.data.worlds.new("World")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Color"].default_value = (*colour, 1)
    scene.world = world


def direct_light_settings(scene, width, height, samples):
    """width x height, Standard view, no dither, transparent film, OpenEXR, and Cycles with
    `samples` samples, no bounces and no denoising."""
    scene.render.resolution_x, scene.render.resolution_y = width, height
    scene.render.resolution_percentage = 100
    scene.view_settings.view_transform = "Standard"
    scene.render.dither_intensity = 0
    scene.render.film_transparent = True
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.cycles.samples = samples
    scene.cycles.max_bounces = 0
    scene.cycles.use_denoising = False


def pixels(path):
    """The RGBA floats of the image at `path`, row by row from the bottom."""
    image = bpy.data.images.load(path)
    p = image.pixels[:]
    bpy.data.images.remove(image)
    return p
