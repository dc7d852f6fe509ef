"""File > Export: "zeroset scene (.yaml)" and "POV-Ray (.pov) via zeroset"; File > Import:
"zeroset scene"."""

import json
import os
import shutil
import tempfile

import bpy
from mathutils import Matrix
from bpy_extras.io_utils import ExportHelper, ImportHelper

from . import convert, engine, gather, runner


def _size(context):
    return engine.output_size(context.scene.render)


def _atomic_write(path, text):
    tmp = path + ".part"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def export_native(context, path):
    """Writes the scene as native YAML at path, its meshes as PLY files in '<stem>_meshes/' beside
    it (referenced relatively). Returns the warnings."""
    width, height = _size(context)
    depsgraph = context.evaluated_depsgraph_get()
    stem = os.path.splitext(os.path.basename(path))[0]
    mesh_dir = os.path.join(os.path.dirname(os.path.abspath(path)), stem + "_meshes")
    with tempfile.TemporaryDirectory(prefix="zeroset-export-") as work:
        doc, warnings = gather.native_scene(depsgraph, work, width, height)
        meshes = [o for o in doc["objects"] if "mesh" in o]
        if meshes:
            os.makedirs(mesh_dir, exist_ok=True)
            for o in meshes:
                shutil.copyfile(os.path.join(work, o["mesh"]["file"]),
                                os.path.join(mesh_dir, o["mesh"]["file"]))
                o["mesh"]["file"] = f"{stem}_meshes/{o['mesh']['file']}"
    header = [f"zeroset scene exported from Blender ({bpy.data.filepath or 'unsaved file'})",
              "axes: native (x, y, z) = Blender (x, z, y); see docs/blender.md"]
    _atomic_write(path, convert.yaml_text(doc, header))
    return warnings


class ExportZerosetScene(bpy.types.Operator, ExportHelper):
    """Export the scene as a zeroset scene: metaballs exactly, meshes as PLY files"""
    bl_idname = "export_scene.zeroset"
    bl_label = "Export zeroset scene"
    filename_ext = ".yaml"
    filter_glob: bpy.props.StringProperty(default="*.yaml", options={"HIDDEN"})

    def execute(self, context):
        try:
            for w in export_native(context, self.filepath):
                self.report({"WARNING"}, w)
        except (ValueError, OSError) as e:
            self.report({"ERROR"}, f"zeroset export: {e}")
            return {"CANCELLED"}
        return {"FINISHED"}


class ExportPovViaZeroset(bpy.types.Operator, ExportHelper):
    """Export the scene to POV-Ray 3.7 through zeroset: Blender's metaballs exactly (an isosurface
    with a certified max_gradient, or a blob where the kernels coincide)"""
    bl_idname = "export_scene.zeroset_pov"
    bl_label = "Export POV-Ray via zeroset"
    filename_ext = ".pov"
    filter_glob: bpy.props.StringProperty(default="*.pov", options={"HIDDEN"})

    def execute(self, context):
        width, height = _size(context)
        try:
            exe = runner.find_executable(engine.preferred_executable())
            with tempfile.TemporaryDirectory(prefix="zeroset-export-") as work:
                doc, warnings = gather.native_scene(context.evaluated_depsgraph_get(), work,
                                                    width, height)
                scene_path = os.path.join(work, "scene.json")
                with open(scene_path, "w") as f:
                    json.dump(doc, f)
                runner.run([exe, "export", scene_path, "-o", self.filepath,
                            "--width", str(width), "--height", str(height)])
        except (runner.ZerosetError, ValueError, OSError) as e:
            self.report({"ERROR"}, f"zeroset: {e}")
            return {"CANCELLED"}
        for w in warnings:
            self.report({"WARNING"}, w)
        return {"FINISHED"}


def import_native(context, path, resolution=64):
    """Brings a zeroset scene (.yaml, .json or .pov) into the current scene: Blender-kernel blobs
    as editable metaballs, every other object as a mesh polygonised by `zeroset mesh`. Returns
    (created objects, messages)."""
    exe = runner.find_executable(engine.preferred_executable())
    created, messages = [], []
    with tempfile.TemporaryDirectory(prefix="zeroset-import-") as work:
        as_json = os.path.join(work, "scene.json")
        runner.run([exe, "import", path, "-o", as_json])
        with open(as_json) as f:
            doc = json.load(f)
        collection = context.collection
        for index, obj in enumerate(doc.get("objects", [])):
            name = obj.get("name") or f"zeroset.{index}"
            ball, reason = convert.metaball_from_blob(obj)
            if ball:
                created.append(_new_metaball(collection, ball))
                continue
            source = obj.get("mesh", {})
            if "vertices" in source or source.get("file", "").lower().endswith(".ply"):
                # A triangle mesh comes back as itself, in its own coordinates.
                if "vertices" in source:
                    verts, faces = source["vertices"], source["triangles"]
                else:
                    verts, faces = convert.read_ply(source["file"])
                matrix = convert.blender_matrix(convert.transform_matrix(obj.get("transform")))
            else:
                ply = os.path.join(work, f"object-{index}.ply")
                runner.run([exe, "mesh", path, "--object", str(index), "-o", ply,
                            "--resolution", str(resolution)])
                verts, faces = convert.mesh_to_blender(*convert.read_ply(ply))
                matrix = None
            mesh = bpy.data.meshes.new(name)
            mesh.from_pydata([tuple(v) for v in verts], [], [tuple(f) for f in faces])
            mesh.update()
            ob = bpy.data.objects.new(name, mesh)
            if matrix:
                ob.matrix_world = Matrix(matrix)
            collection.objects.link(ob)
            created.append(ob)
            if "blob" in obj:
                messages.append(f"'{name}': imported as a mesh because {reason}")
    return created, messages


def _new_metaball(collection, ball):
    mb = bpy.data.metaballs.new(ball["name"])
    mb.threshold = ball["threshold"]
    for el in ball["elements"]:
        e = mb.elements.new(type=el["type"])
        e.co = el["co"]
        e.rotation = el["rotation"]
        e.radius = el["radius"]
        e.stiffness = el["stiffness"]
        e.use_negative = el["use_negative"]
        e.size_x, e.size_y, e.size_z = el["size_x"], el["size_y"], el["size_z"]
    ob = bpy.data.objects.new(ball["name"], mb)
    ob.matrix_world = Matrix(ball["matrix"])  # rows; a plain list would be read as columns
    collection.objects.link(ob)
    return ob


class ImportZerosetScene(bpy.types.Operator, ImportHelper):
    """Import a zeroset scene (.yaml, .json) or a POV-Ray scene (.pov): Blender-kernel blobs become
    editable metaballs, other implicit objects meshes polygonised by zeroset"""
    bl_idname = "import_scene.zeroset"
    bl_label = "Import zeroset scene"
    filter_glob: bpy.props.StringProperty(default="*.yaml;*.json;*.pov", options={"HIDDEN"})
    resolution: bpy.props.IntProperty(
        name="Mesh resolution", default=64, min=4, max=1024,
        description="Facets across each polygonised object (zeroset mesh --resolution)")

    def execute(self, context):
        try:
            created, messages = import_native(context, self.filepath, self.resolution)
        except (runner.ZerosetError, ValueError, OSError, KeyError) as e:
            self.report({"ERROR"}, f"zeroset import: {e}")
            return {"CANCELLED"}
        for m in messages:
            self.report({"INFO"}, m)
        self.report({"INFO"}, f"zeroset import: {len(created)} objects")
        return {"FINISHED"}


CLASSES = (ExportZerosetScene, ExportPovViaZeroset, ImportZerosetScene)


def _menu_export(self, context):
    self.layout.operator(ExportZerosetScene.bl_idname, text="zeroset scene (.yaml)")
    self.layout.operator(ExportPovViaZeroset.bl_idname, text="POV-Ray (.pov) via zeroset")


def _menu_import(self, context):
    self.layout.operator(ImportZerosetScene.bl_idname, text="zeroset scene (.yaml, .json, .pov)")


def register_menus():
    bpy.types.TOPBAR_MT_file_export.append(_menu_export)
    bpy.types.TOPBAR_MT_file_import.append(_menu_import)


def unregister_menus():
    bpy.types.TOPBAR_MT_file_export.remove(_menu_export)
    bpy.types.TOPBAR_MT_file_import.remove(_menu_import)
