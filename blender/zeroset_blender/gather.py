"""The evaluated depsgraph -> plain records for convert.scene (runs inside Blender).

Only this module touches bpy objects; it copies what the conversion needs into lists and dicts,
writes each mesh as a binary PLY next to the scene, and collects one warning per object that
zeroset does not model.
"""

import array
import os

from . import convert

# Object types Blender renders that zeroset does not model; each is left out with a warning.
_UNSUPPORTED = {
    "CURVE": "curve", "SURFACE": "NURBS surface", "FONT": "text", "CURVES": "hair curves",
    "POINTCLOUD": "point cloud", "VOLUME": "volume", "GPENCIL": "grease pencil",
}


def matrix_list(m):
    return [[float(m[i][j]) for j in range(4)] for i in range(4)]


_INTERPOLATION = {"Closest": 0, "Linear": 2, "Cubic": 3, "Smart": 3}  # POV-Ray's interpolate


def image_texture(node, workdir, warn):
    """An Image Texture node feeding Base Color as plain data: the file (a packed image is
    written to workdir), POV-Ray's interpolation, the repeat rule and the colour space; None with a
    warning where it cannot be drawn. Its vector must be the UV map (unlinked, a UV Map node or a
    Texture Coordinate's UV output)."""
    img = node.image
    if img is None:
        return None
    vector = node.inputs["Vector"]
    if vector.is_linked:
        link = vector.links[0]
        src = link.from_node
        if not (src.type == "UVMAP" or (src.type == "TEX_COORD" and link.from_socket.name == "UV")):
            warn(f"image texture '{img.name}': its vector comes from a {src.bl_label} node; only "
                 "UV coordinates are followed (the base colour's value is used)")
            return None
    path = ""
    if img.packed_file is not None:
        ext = os.path.splitext(img.filepath or img.name)[1] or ".png"
        path = os.path.join(workdir, f"image-{_safe(img.name)}{ext}")
        with open(path, "wb") as f:
            f.write(img.packed_file.data)
    elif img.source == "FILE":
        path = bpy_abspath(img.filepath, img.library)
    if not path or not os.path.isfile(path):
        warn(f"image texture '{img.name}': no image file (a generated or unsaved image); the base "
             "colour's value is used")
        return None
    if node.extension != "REPEAT":
        warn(f"image texture '{img.name}': extension {node.extension.lower()} is drawn repeated")
    if node.projection != "FLAT":
        warn(f"image texture '{img.name}': {node.projection.lower()} projection is drawn flat")
    return {"file": path, "interpolate": _INTERPOLATION.get(node.interpolation, 2),
            "linear": img.colorspace_settings.name in ("Non-Color", "Linear", "Raw")}


def bpy_abspath(path, library=None):
    import bpy  # only here: the rest of this module's helpers run without Blender
    return os.path.normpath(bpy.path.abspath(path, library=library))


def principled(mat, workdir=None, warn=lambda text: None):
    """The Principled BSDF feeding the material's output (else the viewport values), as plain
    numbers; an Image Texture node on Base Color is followed (image_texture), other textures
    are not (their inputs' default values are used)."""
    rec = {"base_color": tuple(mat.diffuse_color)[:3], "metallic": mat.metallic,
           "roughness": mat.roughness}
    if mat.use_nodes and mat.node_tree:
        nodes = [n for n in mat.node_tree.nodes if n.type == "BSDF_PRINCIPLED"]
        out = next((n for n in mat.node_tree.nodes
                    if n.type == "OUTPUT_MATERIAL" and n.is_active_output), None)
        if out and out.inputs["Surface"].is_linked:
            linked = out.inputs["Surface"].links[0].from_node
            if linked.type == "BSDF_PRINCIPLED":
                nodes = [linked]
        if nodes:
            n = nodes[0]
            value = lambda name, default: (n.inputs[name].default_value
                                           if name in n.inputs else default)
            rec = {"base_color": tuple(n.inputs["Base Color"].default_value)[:3],
                   "metallic": value("Metallic", 0.0), "specular": value("Specular", 0.5),
                   "roughness": value("Roughness", 0.5),
                   "transmission": value("Transmission", 0.0), "ior": value("IOR", 1.45),
                   "emission": tuple(value("Emission", (0, 0, 0, 1)))[:3],
                   "emission_strength": value("Emission Strength", 1.0),
                   "alpha": value("Alpha", 1.0)}
            base = n.inputs["Base Color"]
            if base.is_linked and workdir is not None:
                src = base.links[0].from_node
                texture = image_texture(src, workdir, warn) if src.type == "TEX_IMAGE" else None
                if src.type != "TEX_IMAGE":
                    warn(f"a {src.bl_label} node on Base Color is not followed (its default "
                         "value is used)")
                if texture:
                    rec["base_texture"] = texture
    return rec


def world_color(world):
    if world is None:
        return (0.0, 0.0, 0.0)
    if world.use_nodes and world.node_tree:
        out = next((n for n in world.node_tree.nodes
                    if n.type == "OUTPUT_WORLD" and n.is_active_output), None)
        if out and out.inputs["Surface"].is_linked:
            bg = out.inputs["Surface"].links[0].from_node
            if bg.type == "BACKGROUND":
                c = bg.inputs["Color"].default_value
                s = bg.inputs["Strength"].default_value
                return (c[0] * s, c[1] * s, c[2] * s)
    return tuple(world.color)


def write_ply(path, mesh, uv=False):
    """Binary little-endian PLY of the mesh's triangles in its object's space, with vertex normals
    when any face is smooth-shaded (zeroset blends them across each triangle). With uv (and a UV
    map), each triangle corner is its own vertex carrying the active UV map's coordinates as s, t
    (zeroset's reader joins the identical ones). Returns the triangle count and whether UVs were
    written."""
    mesh.calc_loop_triangles()
    nv, nt = len(mesh.vertices), len(mesh.loop_triangles)
    co = array.array("f", bytes(4 * 3 * nv))
    mesh.vertices.foreach_get("co", co)
    smooth = any(p.use_smooth for p in mesh.polygons)
    no = None
    if smooth:
        no = array.array("f", bytes(4 * 3 * nv))
        mesh.vertices.foreach_get("normal", no)
    tri = array.array("i", bytes(4 * 3 * nt))
    mesh.loop_triangles.foreach_get("vertices", tri)
    layer = mesh.uv_layers.active if uv else None
    fields = 3 + (3 if smooth else 0) + (2 if layer else 0)
    if layer is not None:
        loops = array.array("i", bytes(4 * 3 * nt))
        mesh.loop_triangles.foreach_get("loops", loops)
        st = array.array("f", bytes(4 * 2 * len(mesh.loops)))
        layer.data.foreach_get("uv", st)
        data = array.array("f", bytes(4 * fields * 3 * nt))
        for k in range(3):
            data[k::fields] = array.array("f", (co[3 * v + k] for v in tri))
            if smooth:
                data[3 + k::fields] = array.array("f", (no[3 * v + k] for v in tri))
        for k in range(2):
            data[fields - 2 + k::fields] = array.array("f", (st[2 * lp + k] for lp in loops))
        nv, tri = 3 * nt, array.array("i", range(3 * nt))
    elif smooth:
        data = array.array("f", bytes(4 * 6 * nv))
        for k in range(3):
            data[k::6] = co[k::3]
            data[3 + k::6] = no[k::3]
    else:
        data = co
    tb = tri.tobytes()
    faces = bytearray(13 * nt)  # each face: uchar 3, then three int32
    faces[0::13] = b"\x03" * nt
    for k in range(12):
        faces[1 + k::13] = tb[k::12]
    header = ["ply", "format binary_little_endian 1.0", f"element vertex {nv}",
              "property float x", "property float y", "property float z"]
    if smooth:
        header += ["property float nx", "property float ny", "property float nz"]
    if layer is not None:
        header += ["property float s", "property float t"]
    header += [f"element face {nt}", "property list uchar int vertex_indices", "end_header"]
    with open(path, "wb") as f:
        f.write(("\n".join(header) + "\n").encode("ascii"))
        f.write(data.tobytes())
        f.write(bytes(faces))
    return nt, layer is not None


def _safe(name):
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in name)


def gather(depsgraph, workdir, width, height):
    """Plain data for convert.scene from the evaluated depsgraph; meshes are written to workdir."""
    scene = depsgraph.scene
    data = {"width": width, "height": height, "metaballs": [], "meshes": [], "lights": [],
            "materials": {}, "warnings": []}
    warned = set()

    def warn(ob, text):
        if ob.name not in warned:
            warned.add(ob.name)
            data["warnings"].append(f"{ob.type.lower()} '{ob.name}': {text}")

    def material_name(ob):
        mat = ob.active_material
        if mat is None:
            return None
        if mat.name not in data["materials"]:
            data["materials"][mat.name] = principled(
                mat, workdir, lambda text: data["warnings"].append(f"material '{mat.name}': {text}"))
        return mat.name

    def textured(name):
        return bool(name) and "base_texture" in data["materials"][name]

    mesh_files = {}
    for inst in depsgraph.object_instances:
        ob = inst.object
        kind = ob.type
        for ps in getattr(ob, "particle_systems", []):
            if ps.settings.type == "HAIR" and ps.settings.render_type == "PATH":
                warn(ob, "hair particles are not modelled by zeroset; left out")
        if kind == "META":
            if inst.is_instance:
                warn(ob, "instanced metaballs are not supported; left out")
                continue
            mb = ob.data
            if textured(material_name(ob)):
                warn(ob, "metaballs have no UV map for an image texture; drawn in the base colour")
            data["metaballs"].append({
                "name": ob.name, "matrix": matrix_list(ob.matrix_world),
                "threshold": mb.threshold, "material": material_name(ob),
                "elements": [{"type": e.type, "co": tuple(e.co), "rotation": tuple(e.rotation),
                              "radius": e.radius, "stiffness": e.stiffness,
                              "size_x": e.size_x, "size_y": e.size_y, "size_z": e.size_z,
                              "use_negative": e.use_negative, "hide": e.hide}
                             for e in mb.elements]})
        elif kind == "MESH":
            if ob.original.type == "META":
                continue  # Blender's polygonisation of a metaball family: traced exactly instead
            key = ob.name
            mat = material_name(ob)
            if key not in mesh_files:
                mesh = ob.to_mesh()
                try:
                    if len(mesh.polygons) == 0:
                        mesh_files[key] = None
                    else:
                        path = os.path.join(workdir, f"mesh-{len(mesh_files)}-{_safe(ob.name)}.ply")
                        _, uvs = write_ply(path, mesh, uv=textured(mat))
                        mesh_files[key] = (os.path.basename(path), uvs)
                finally:
                    ob.to_mesh_clear()
            if mesh_files[key]:
                file, uvs = mesh_files[key]
                if textured(mat) and not uvs:
                    warn(ob, "has no UV map for its image texture; drawn in the base colour")
                data["meshes"].append({"name": ob.name, "file": file,
                                       "matrix": matrix_list(inst.matrix_world),
                                       "material": mat, "uv": uvs})
        elif kind == "LIGHT":
            lt = ob.data
            rec = {"name": ob.name, "type": lt.type, "matrix": matrix_list(inst.matrix_world),
                   "color": tuple(lt.color), "energy": lt.energy,
                   "shadow_soft_size": getattr(lt, "shadow_soft_size", 0.0)}
            cycles = getattr(lt, "cycles", None)  # Cycles' Cast Shadow, else EEVEE's Shadow
            rec["use_shadow"] = bool(cycles.cast_shadow if cycles is not None else lt.use_shadow)
            if lt.type == "SUN":
                rec["angle"] = lt.angle
            elif lt.type == "SPOT":
                rec.update(spot_size=lt.spot_size, spot_blend=lt.spot_blend)
            elif lt.type == "AREA":
                rec.update(shape=lt.shape, size=lt.size, size_y=lt.size_y,
                           spread=getattr(lt, "spread", 3.141592653589793))
            data["lights"].append(rec)
        elif kind in _UNSUPPORTED:
            warn(ob, f"{_UNSUPPORTED[kind]} objects are not modelled by zeroset; left out")

    cam = scene.camera
    if cam is not None:
        cam_eval = cam.evaluated_get(depsgraph)
        c = cam_eval.data
        data["camera"] = {
            "type": c.type, "matrix": matrix_list(cam_eval.matrix_world), "lens": c.lens,
            "sensor_width": c.sensor_width, "sensor_height": c.sensor_height,
            "sensor_fit": c.sensor_fit, "shift_x": c.shift_x, "shift_y": c.shift_y,
            "ortho_scale": c.ortho_scale,
            "pixel_aspect_x": scene.render.pixel_aspect_x,
            "pixel_aspect_y": scene.render.pixel_aspect_y}
    data["world"] = world_color(scene.world)
    return data


def native_scene(depsgraph, workdir, width, height):
    """(native scene dict, warnings) for the depsgraph; raises ValueError with a message for a
    scene zeroset cannot render at all (no camera, nothing to draw)."""
    return convert.scene(gather(depsgraph, workdir, width, height))
