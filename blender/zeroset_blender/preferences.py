"""The add-on's preferences: where the zeroset executable is."""

import bpy


class ZerosetPreferences(bpy.types.AddonPreferences):
    bl_idname = __package__

    executable: bpy.props.StringProperty(
        name="zeroset executable",
        description="Path of the zeroset program; empty: the first 'zeroset' on PATH",
        subtype="FILE_PATH", default="")

    def draw(self, context):
        self.layout.prop(self, "executable")
