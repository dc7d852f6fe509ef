"""The "zeroset" render engine: F12 (and `blender -b ... -E ZEROSET -f N`) renders the evaluated
scene through the zeroset executable and loads its multilayer EXR (Combined, Depth, Normal)."""

import json
import os
import tempfile

import bpy

from . import gather, runner


def output_size(render):
    """Blender's pixel size: resolution scaled by the percentage, rounded down as Blender does."""
    pct = render.resolution_percentage
    return max(1, render.resolution_x * pct // 100), max(1, render.resolution_y * pct // 100)


def border_window(render, width, height):
    """The border as a pixel window (x0, y0, x1, y1), y down from the top as zeroset counts, or
    None for the whole frame. Blender truncates border * size to whole pixels."""
    if not render.use_border:
        return None
    x0, x1 = int(render.border_min_x * width), int(render.border_max_x * width)
    yb0, yb1 = int(render.border_min_y * height), int(render.border_max_y * height)
    if x1 <= x0 or yb1 <= yb0:
        return None
    return x0, height - yb1, x1, height - yb0


def preferred_executable():
    """The executable set in the add-on's preferences, or "" (then PATH decides)."""
    try:
        addon = bpy.context.preferences.addons.get(__package__)
    except AttributeError:  # no preferences in this context
        return ""
    return addon.preferences.executable if addon else ""


def render_args(exe, scene_path, exr_path, layer, width, height, window, transparent):
    args = [exe, "render", scene_path, "-o", exr_path, "--exr-layout", "blender",
            "--view-layer", layer, "--width", str(width), "--height", str(height),
            "--progress", "lines"]
    if window:
        args += ["--crop", ",".join(str(v) for v in window)]
    if transparent:
        args.append("--transparent")
    return args


class ZerosetRenderEngine(bpy.types.RenderEngine):
    bl_idname = "ZEROSET"
    bl_label = "zeroset"
    bl_use_preview = False
    bl_use_postprocess = True

    def update_render_passes(self, scene=None, renderlayer=None):
        self.register_pass(scene, renderlayer, "Combined", 4, "RGBA", "COLOR")
        self.register_pass(scene, renderlayer, "Depth", 1, "Z", "VALUE")
        self.register_pass(scene, renderlayer, "Normal", 3, "XYZ", "VECTOR")

    def render(self, depsgraph):
        scene = depsgraph.scene
        layer = depsgraph.view_layer.name
        width, height = output_size(scene.render)
        window = border_window(scene.render, width, height)
        with tempfile.TemporaryDirectory(prefix="zeroset-blender-") as work:
            try:
                exe = runner.find_executable(preferred_executable())
                self.update_stats("", "zeroset: converting the scene")
                doc, warnings = gather.native_scene(depsgraph, work, width, height)
                for w in warnings:
                    self.report({"WARNING"}, w)
                scene_path = os.path.join(work, "scene.json")
                with open(scene_path, "w") as f:
                    json.dump(doc, f)
                exr = os.path.join(work, "render.exr")
                self.update_stats("", "zeroset: rendering")
                done = runner.run(
                    render_args(exe, scene_path, exr, layer, width, height, window,
                                scene.render.film_transparent),
                    on_progress=lambda d, t: self.update_progress(d / t if t else 1.0),
                    should_stop=self.test_break)
                if done is None:  # cancelled
                    return
                if not os.path.isfile(exr):
                    raise runner.ZerosetError("zeroset wrote no image")
            except (runner.ZerosetError, ValueError, OSError) as e:
                # Reported, not raised: an exception here would leave Blender's black frame and a
                # zero exit status; an error report fails the render (exit 1 in batch mode).
                self.report({"ERROR"}, f"zeroset: {e}")
                return
            w, h = width, height
            if window:  # the result's coordinates start at the border's corner
                w, h = window[2] - window[0], window[3] - window[1]
            result = self.begin_result(0, 0, w, h, layer=layer)
            result.load_from_file(exr)
            self.end_result(result)
