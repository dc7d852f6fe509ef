"""zeroset for Blender: a render engine that ray-traces metaballs exactly (Blender's own cubic
kernel, no polygonisation) and meshes, plus export to the native scene and to POV-Ray and import
back. Docs: docs/blender.md in the zeroset repository."""

bl_info = {
    "name": "zeroset",
    "author": "zeroset developers",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "Render Properties > Render Engine; File > Export / Import",
    "description": "Exact implicit-surface rendering with zeroset; zeroset and POV-Ray export",
    "category": "Render",
}

if "bpy" in locals():  # reloading the add-on (F3 > Reload Scripts)
    import importlib
    for _m in (convert, gather, runner, engine, operators, preferences):  # noqa: F821
        importlib.reload(_m)

import bpy

from . import convert, engine, gather, operators, preferences, runner  # noqa: F401

_CLASSES = (preferences.ZerosetPreferences, engine.ZerosetRenderEngine) + operators.CLASSES


def _compatible_panels():
    """Blender's own panels that list the engines they show for: add zeroset where they show for
    the built-in renderer (dimensions, output, colour management, ...)."""
    for panel in bpy.types.Panel.__subclasses__():
        engines = getattr(panel, "COMPAT_ENGINES", None)
        if engines is not None and "BLENDER_RENDER" in engines:
            yield panel


def register():
    for cls in _CLASSES:
        bpy.utils.register_class(cls)
    for panel in _compatible_panels():
        panel.COMPAT_ENGINES.add(engine.ZerosetRenderEngine.bl_idname)
    operators.register_menus()


def unregister():
    operators.unregister_menus()
    for panel in _compatible_panels():
        panel.COMPAT_ENGINES.discard(engine.ZerosetRenderEngine.bl_idname)
    for cls in reversed(_CLASSES):
        bpy.utils.unregister_class(cls)
