"""Blender data -> the native zeroset scene (docs/blender.md).

Everything here is plain Python over plain data (nested lists, dicts, numbers), so the tests can
call it with the system Python and no Blender. `gather.py` reads the evaluated depsgraph into these
plain records; this module turns them into the native scene dict that `zeroset` reads as JSON.

Axes. Blender is right-handed with z up; zeroset, like POV-Ray, is left-handed with y up. One
matrix converts: native = AXES * blender, i.e. (x, y, z) -> (x, z, y). It is its own inverse and
has determinant -1, which is exactly the change of handedness. It is applied here and nowhere else
(`to_native_point`, `to_native_vector`, `object_matrix`); `zeroset render --exr-layout blender`
writes its Normal pass back in Blender's axes with the same swap.
"""

import array
import json
import math
import re
import struct

# ---- small matrix algebra (row-major nested lists; no mathutils outside Blender) ----------------

AXES = [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]]


def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(len(b))) for j in range(len(b[0]))]
            for i in range(len(a))]


def mat_vec(m, v):
    return [sum(m[i][k] * v[k] for k in range(len(v))) for i in range(len(m))]


def transpose(m):
    return [list(r) for r in zip(*m)]


def linear(m4):
    """The upper-left 3x3 of a 4x4 matrix."""
    return [list(m4[i][:3]) for i in range(3)]


def translation(m4):
    return [m4[0][3], m4[1][3], m4[2][3]]


def det3(m):
    return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))


def inverse3(m):
    d = det3(m)
    if d == 0.0:
        raise ValueError("singular matrix")
    c = [[m[(j + 1) % 3][(i + 1) % 3] * m[(j + 2) % 3][(i + 2) % 3]
          - m[(j + 1) % 3][(i + 2) % 3] * m[(j + 2) % 3][(i + 1) % 3] for j in range(3)]
         for i in range(3)]
    return [[c[i][j] / d for j in range(3)] for i in range(3)]


def affine(lin, t):
    return [lin[0] + [t[0]], lin[1] + [t[1]], lin[2] + [t[2]], [0.0, 0.0, 0.0, 1.0]]


def inverse_affine(m4):
    li = inverse3(linear(m4))
    t = mat_vec(li, translation(m4))
    return affine(li, [-t[0], -t[1], -t[2]])


def quat_to_mat3(q):
    """Blender's (w, x, y, z) unit quaternion as a rotation matrix."""
    w, x, y, z = q
    n = math.sqrt(w * w + x * x + y * y + z * z) or 1.0
    w, x, y, z = w / n, x / n, y / n, z / n
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def euler_xyz_degrees(r):
    """Angles (ax, ay, az) with r = Rz(az) Ry(ay) Rx(ax): zeroset's and POV-Ray's `rotate <ax, ay, az>`
    (about x first, then y, then z), which is also Blender's 'XYZ' Euler order."""
    sy = max(-1.0, min(1.0, -r[2][0]))
    ay = math.asin(sy)
    if abs(sy) < 1.0 - 1e-12:
        ax = math.atan2(r[2][1], r[2][2])
        az = math.atan2(r[1][0], r[0][0])
    else:  # gimbal lock: only ax - az (or ax + az) is defined; put it all in ax
        ax = math.atan2(-r[1][2], r[1][1])
        az = 0.0
    return [math.degrees(ax), math.degrees(ay), math.degrees(az)]


def sym_eigen3(s, sweeps=50):
    """Eigenvalues and eigenvectors (columns) of a symmetric 3x3 matrix, by Jacobi rotations."""
    a = [row[:] for row in s]
    v = [[1.0 if i == j else 0.0 for j in range(3)] for i in range(3)]
    for _ in range(sweeps):
        off = sum(a[i][j] ** 2 for i in range(3) for j in range(3) if i != j)
        if off < 1e-30 * max(1e-300, sum(a[i][i] ** 2 for i in range(3))):
            break
        for p in range(3):
            for q in range(p + 1, 3):
                if a[p][q] == 0.0:
                    continue
                theta = (a[q][q] - a[p][p]) / (2 * a[p][q])
                t = math.copysign(1.0, theta) / (abs(theta) + math.sqrt(theta * theta + 1))
                c = 1 / math.sqrt(t * t + 1)
                sn = t * c
                for k in range(3):  # a <- a J
                    akp, akq = a[k][p], a[k][q]
                    a[k][p], a[k][q] = c * akp - sn * akq, sn * akp + c * akq
                for k in range(3):  # a <- J^T a
                    apk, aqk = a[p][k], a[q][k]
                    a[p][k], a[q][k] = c * apk - sn * aqk, sn * apk + c * aqk
                for k in range(3):
                    vkp, vkq = v[k][p], v[k][q]
                    v[k][p], v[k][q] = c * vkp - sn * vkq, sn * vkp + c * vkq
    return [a[i][i] for i in range(3)], v


def proper(r):
    """A rotation from an orthogonal matrix: flip the last column if it is a reflection. Blender's
    element fields are symmetric in each frame axis, so the flip leaves them unchanged."""
    if det3(r) < 0:
        return [[r[i][0], r[i][1], -r[i][2]] for i in range(3)]
    return r


def uniform_scale(m3, tol=1e-5):
    """(s, rotation) when m3 = s * rotation (up to a reflection), else None. The tolerance is
    relative and allows for Blender's single-precision matrices."""
    mtm = mat_mul(transpose(m3), m3)
    s2 = (mtm[0][0] + mtm[1][1] + mtm[2][2]) / 3
    if s2 <= 0:
        return None
    for i in range(3):
        for j in range(3):
            if abs(mtm[i][j] - (s2 if i == j else 0.0)) > tol * s2:
                return None
    s = math.sqrt(s2)
    return s, proper([[m3[i][j] / s for j in range(3)] for i in range(3)])


# ---- axes -----------------------------------------------------------------------------------


def to_native_point(p):
    return [p[0], p[2], p[1]]


to_native_vector = to_native_point


def object_matrix(m4):
    """A Blender object's matrix_world (local -> Blender world) as the native `matrix` transform
    (local -> native world = AXES * M): POV-Ray's 12 numbers, column by column."""
    m = mat_mul(AXES, linear(m4))
    t = to_native_point(translation(m4))
    return [m[0][0], m[1][0], m[2][0], m[0][1], m[1][1], m[2][1],
            m[0][2], m[1][2], m[2][2], t[0], t[1], t[2]]


def is_identity(m4, tol=1e-12):
    return all(abs(m4[i][j] - (1.0 if i == j else 0.0)) <= tol for i in range(4) for j in range(4))


def _f32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


def clean(x):
    """A value as the shortest decimal that reads back to the same single-precision number, the
    precision Blender stores: the 0.3 a person typed is written 0.3, not 0.30000001192092896.
    Lists are cleaned element by element."""
    if isinstance(x, (list, tuple)):
        return [clean(v) for v in x]
    x = float(x)
    if x == 0 or not math.isfinite(x) or abs(x) > 3.0e38 or abs(x) < 1.0e-37:
        return 0.0 if x == 0 else x
    target = _f32(x)
    for digits in range(1, 10):
        v = float(f"{x:.{digits}g}")
        if _f32(v) == target:
            return v
    return x


# ---- metaballs ------------------------------------------------------------------------------

_FAMILY = re.compile(r"^(.*)\.([0-9]+)$")


def family_name(name):
    """Blender's family rule: names equal once a trailing '.NNN' is stripped form one field; the
    number orders the members (no suffix counts as 0). 'Mball.001' -> ('Mball', 1);
    'Mball.foo' and 'Mball_001' are names of their own."""
    m = _FAMILY.match(name)
    if m:
        return m.group(1), int(m.group(2))
    return name, 0


def metaball_families(objects):
    """Group metaball records ({'name', 'matrix', 'threshold', 'elements', ...}) into families:
    a list of (basis, members) in the order the bases first appear; the basis is the member
    with the lowest number, as Blender polygonises a family onto it."""
    groups = {}
    order = []
    for ob in objects:
        base, number = family_name(ob["name"])
        if base not in groups:
            groups[base] = []
            order.append(base)
        groups[base].append((number, ob["name"], ob))
    families = []
    for base in order:
        members = [ob for _, _, ob in sorted(groups[base], key=lambda e: (e[0], e[1]))]
        families.append((members[0], members))
    return families


STIFFNESS_MAX = 10.0  # Blender clamps a stiffness above 10 when it evaluates the field


def element_component(el, rel, owner):
    """One Blender metaball element as a native blob component, in the basis object's space.
    `rel` is basis^-1 * member matrix (identity for the basis's own elements). Returns
    (component or None, warning or None)."""
    label = f"metaball '{owner}', {el['type'].lower()} element"
    stiffness = min(float(el.get("stiffness", 2.0)), STIFFNESS_MAX)
    strength = -stiffness if el.get("use_negative") else stiffness
    radius = float(el.get("radius", 2.0))
    if el.get("hide"):
        return None, None
    if strength == 0 or radius <= 0:
        return None, None  # contributes nothing to the field
    # The element's frame in the basis space: rel * translate(co) * rotate(quaternion).
    co = [float(c) for c in el["co"]]
    lin = mat_mul(linear(rel), quat_to_mat3(el.get("rotation", (1.0, 0.0, 0.0, 0.0))))
    centre = mat_vec(linear(rel), co)
    centre = [centre[i] + rel[i][3] for i in range(3)]
    size = [float(el.get("size_x", 1.0)), float(el.get("size_y", 1.0)), float(el.get("size_z", 1.0))]
    kind = el["type"]
    comp = {"radius": clean(radius), "strength": clean(strength)}
    us = uniform_scale(lin)
    if kind in ("BALL", "ELLIPSOID") and (us is None or kind == "ELLIPSOID"):
        # r = |S^-1 Q^T (p - c)| for any linear frame B = lin * diag(size): B B^T = U S^2 U^T.
        s = size if kind == "ELLIPSOID" else [1.0, 1.0, 1.0]
        b = [[lin[i][j] * s[j] for j in range(3)] for i in range(3)]
        vals, vecs = sym_eigen3(mat_mul(b, transpose(b)))
        if min(vals) <= 0:
            return None, f"{label}: a zero size or scale, left out"
        comp["ellipsoid"] = clean(centre)
        comp["size"] = clean([math.sqrt(v) for v in vals])
        comp["rotate"] = clean(euler_xyz_degrees(proper(vecs)))
        return comp, None
    if us is None:
        return None, (f"{label}: its object is scaled unevenly relative to the family's basis, "
                      "which zeroset's components cannot express; left out")
    s, rot = us
    comp["radius"] = clean(radius * s)
    if kind == "BALL":
        comp["point"] = clean(centre)
    elif kind == "CAPSULE" and size[0] <= 0:
        comp["point"] = clean(centre)  # a capsule of no length is a ball
    elif kind == "CAPSULE":
        half = [rot[i][0] * size[0] * s for i in range(3)]
        comp["segment"] = clean([[centre[i] - half[i] for i in range(3)],
                                 [centre[i] + half[i] for i in range(3)]])
    elif kind == "PLANE":
        comp["plane"] = clean(centre)
        comp["size"] = clean([size[0] * s, size[1] * s])
        comp["rotate"] = clean(euler_xyz_degrees(rot))
    elif kind == "CUBE":
        comp["cube"] = clean(centre)
        comp["size"] = clean([size[0] * s, size[1] * s, size[2] * s])
        comp["rotate"] = clean(euler_xyz_degrees(rot))
    else:
        return None, f"{label}: unknown element type, left out"
    return comp, None


def blob_from_family(basis, members):
    """A family as one native blob object with Blender's kernel. Returns (object or None,
    warnings)."""
    warnings = []
    try:
        basis_inv = inverse_affine(basis["matrix"])
    except ValueError:
        return None, [f"metaball '{basis['name']}': a zero scale, not rendered (as in Blender)"]
    components = []
    for ob in members:
        try:
            inverse_affine(ob["matrix"])
        except ValueError:
            continue  # Blender drops the elements of a member with a zero scale
        rel = mat_mul(basis_inv, ob["matrix"])
        for el in ob["elements"]:
            comp, warning = element_component(el, rel, ob["name"])
            if warning:
                warnings.append(warning)
            if comp:
                components.append(comp)
    if not components:
        return None, warnings
    obj = {
        "name": basis["name"],
        "blob": {"kernel": "blender", "blend": "sum", "threshold": clean(basis["threshold"]),
                 "components": components},
    }
    # Always written, even for the identity: the axis change is in it.
    obj["transform"] = [{"matrix": clean(object_matrix(basis["matrix"]))}]
    if basis.get("material") is not None:
        obj["material"] = basis["material"]
    return obj, warnings


# ---- camera ---------------------------------------------------------------------------------


def _unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


def camera(cam, width, height):
    """Blender's camera ({'type', 'matrix', 'lens', 'sensor_width', 'sensor_height',
    'sensor_fit', 'shift_x', 'shift_y', 'ortho_scale', 'pixel_aspect_x', 'pixel_aspect_y'}) as the
    native camera with explicit vectors, framing the image as Blender does
    (BKE_camera_params_compute_viewplane): the sensor (or ortho_scale) spans the fitted axis,
    AUTO fits the larger side, and shift moves the image by a fraction of that span."""
    m = cam["matrix"]
    right = to_native_vector(_unit([m[0][0], m[1][0], m[2][0]]))
    up = to_native_vector(_unit([m[0][1], m[1][1], m[2][1]]))
    forward = to_native_vector(_unit([-m[0][2], -m[1][2], -m[2][2]]))
    location = to_native_point(translation(m))
    ax, ay = float(cam.get("pixel_aspect_x", 1.0)), float(cam.get("pixel_aspect_y", 1.0))
    sx, sy = width * ax, height * ay
    fit = cam.get("sensor_fit", "AUTO")
    if fit == "AUTO":
        horizontal = sx >= sy
        sensor = cam.get("sensor_width", 36.0)
    else:
        horizontal = fit == "HORIZONTAL"
        sensor = cam.get("sensor_width", 36.0) if horizontal else cam.get("sensor_height", 24.0)
    if cam.get("type", "PERSP") == "ORTHO":
        span = cam.get("ortho_scale", 6.0)
    else:
        span = sensor
    w, h = (span, span * sy / sx) if horizontal else (span * sx / sy, span)
    shift = [cam.get("shift_x", 0.0) * span, cam.get("shift_y", 0.0) * span]
    offset = [right[i] * shift[0] + up[i] * shift[1] for i in range(3)]
    native = {"right": clean([c * w for c in right]), "up": clean([c * h for c in up])}
    if cam.get("type", "PERSP") == "ORTHO":
        native = {"type": "orthographic",
                  "location": clean([location[i] + offset[i] for i in range(3)]),
                  "direction": clean(forward), **native}
    elif cam.get("type", "PERSP") == "PERSP":
        lens = cam.get("lens", 50.0)
        native = {"location": clean(location),
                  "direction": clean([forward[i] * lens + offset[i] for i in range(3)]), **native}
    else:
        raise ValueError("panoramic cameras are not supported")
    return native


# ---- lights, materials, world ---------------------------------------------------------------

SUN_DISTANCE = 1.0e6
POINT_FADE_MIN = 1.0e-3  # a point light of radius 0: 1 / (d^2 + this^2) for 1 / d^2
SOFT_SAMPLES = 9  # an area light's grid, n x n, sampled adaptively (corners first)


def _soft(axis1, axis2, circular):
    """A native area light over axis1 x axis2 (full widths), adaptive. Not jittered: 81 levels
    show no bands, and without jitter POV-Ray draws the same penumbra (the export compares)."""
    return {"axis1": clean(axis1), "axis2": clean(axis2), "size": [SOFT_SAMPLES, SOFT_SAMPLES],
            "adaptive": 1, "jitter": False, "circular": bool(circular), "orient": False}


def light(lt):
    """A Blender light ({'name', 'type', 'matrix', 'color', 'energy', 'shadow_soft_size',
    'angle', 'spot_size', 'spot_blend', 'shape', 'size', 'size_y', 'spread', 'use_shadow'}) as
    the native light that sheds what Cycles' light sheds on a diffuse surface (docs/blender.md,
    "Lights"). The native diffuse term is albedo x colour x cos, Cycles' is albedo / pi x
    irradiance, so every colour below is the irradiance / pi it stands for. Returns
    (light, warning or None)."""
    m = lt["matrix"]
    kind = lt["type"]
    pos = translation(m)
    x_axis = [m[0][0], m[1][0], m[2][0]]
    y_axis = [m[0][1], m[1][1], m[2][1]]
    aim = _unit([-m[0][2], -m[1][2], -m[2][2]])  # Blender's lights shine along their -Z
    color = [float(c) for c in lt.get("color", (1.0, 1.0, 1.0))]
    energy = float(lt.get("energy", 10.0))
    lost = []
    native = {"position": clean(to_native_point(pos))}
    if kind == "SUN":
        # Irradiance = strength on a surface facing the sun; parallel rays, and the sun's angular
        # diameter as a disc of that angle at SUN_DISTANCE.
        far = [pos[i] - aim[i] * SUN_DISTANCE for i in range(3)]
        native = {"position": clean(to_native_point(far)), "parallel": True,
                  "point_at": clean(to_native_point(pos))}
        scale = energy / math.pi
        angle = float(lt.get("angle", 0.0))
        if angle > 0:
            width = 2 * SUN_DISTANCE * math.tan(min(angle, 3.0) / 2)
            native["area_light"] = _soft(to_native_vector([c * width for c in _unit(x_axis)]),
                                         to_native_vector([c * width for c in _unit(y_axis)]),
                                         True)
    elif kind in ("POINT", "SPOT"):
        # A sphere of radius r and power P lights a point at distance d with irradiance
        # P / (4 pi (d^2 + r^2)) (Cycles samples it as a disc facing the point): POV-Ray's fade
        # 2 / (1 + (d / r)^2) with fade_power 2, times P / (8 pi^2 r^2).
        r = float(lt.get("shadow_soft_size", 0.0))
        fade = max(r, POINT_FADE_MIN)
        scale = energy / (8 * math.pi * math.pi * fade * fade)
        native.update({"fade_distance": clean(fade), "fade_power": 2})
        if r > 0:
            # The disc faces each lit point; POV-Ray's `orient` turns a circular grid so.
            native["area_light"] = {**_soft(to_native_vector([2 * r, 0, 0]),
                                            to_native_vector([0, 2 * r, 0]), True),
                                    "orient": True}
        if kind == "SPOT":
            # Cycles: cos(theta) x smoothstep over the outer (1 - cos(half)) x blend of the cone's
            # cosine; POV-Ray's spotlight: cos^tightness x the same cubic between falloff and
            # radius.
            half = min(float(lt.get("spot_size", math.radians(45))), math.pi) / 2
            blend = min(max(float(lt.get("spot_blend", 0.15)), 0.0), 1.0)
            inner = math.cos(half) + (1 - math.cos(half)) * blend
            native.update({"type": "spotlight", "point_at": clean(to_native_point(
                [pos[i] + aim[i] for i in range(3)])), "radius": clean(math.degrees(
                    math.acos(min(inner, 1.0)))), "falloff": clean(math.degrees(half)),
                "tightness": 1})
    elif kind == "AREA":
        # Cycles' area light has radiance P / (4 A) (measured: docs/blender.md), one-sided and
        # Lambertian; from afar it gives irradiance P cos(emitter) cos(surface) / (4 d^2). POV-Ray:
        # a spotlight of tightness 1 over the hemisphere (the emitter's cosine), inverse-square
        # from the centre, held finite within half the radius of a disc of the same area
        # (R / 2: fade_power 2), with the shape as the area light's grid.
        shape = lt.get("shape", "SQUARE")
        sx = float(lt.get("size", 0.25))
        sy = float(lt.get("size_y", sx)) if shape in ("RECTANGLE", "ELLIPSE") else sx
        axis1 = [c * sx for c in x_axis]
        axis2 = [c * sy for c in y_axis]
        cross = [axis1[1] * axis2[2] - axis1[2] * axis2[1], axis1[2] * axis2[0] -
                 axis1[0] * axis2[2], axis1[0] * axis2[1] - axis1[1] * axis2[0]]
        area = math.sqrt(sum(c * c for c in cross))
        circular = shape in ("DISK", "ELLIPSE")
        if circular:
            area *= math.pi / 4
        fade = max(math.sqrt(area / math.pi) / 2, POINT_FADE_MIN)
        scale = energy / (8 * math.pi * fade * fade)
        native.update({"type": "spotlight", "point_at": clean(to_native_point(
            [pos[i] + aim[i] for i in range(3)])), "radius": 90, "falloff": 90, "tightness": 1,
            "fade_distance": clean(fade), "fade_power": 2})
        if area > 0:
            native["area_light"] = _soft(to_native_vector(axis1), to_native_vector(axis2),
                                         circular)
        if float(lt.get("spread", math.pi)) < math.pi - 1e-6:
            lost.append("the spread (light leaves over the whole hemisphere)")
    else:
        raise ValueError(f"light '{lt['name']}': unknown light type {kind}")
    native["color"] = clean([c * scale for c in color])
    if not lt.get("use_shadow", True):
        native["shadowless"] = True
        lost.append("highlights (a light that casts no shadow has none in zeroset)")
    if not lost:
        return native, None
    return native, f"light '{lt['name']}' ({kind.lower()}): approximated; lost: " + ", ".join(lost)


def _clamp01(v):
    return min(max(float(v), 0.0), 1.0)


def material(mat):
    """A Principled BSDF ({'base_color', 'metallic', 'specular', 'roughness', 'transmission',
    'ior', 'emission', 'emission_strength', 'alpha'}) as the native classic finish, by the rules
    in docs/blender.md ("Materials"). Returns the native material."""
    base = [_clamp01(c) for c in list(mat.get("base_color", (0.8, 0.8, 0.8)))[:3]]
    metal = _clamp01(mat.get("metallic", 0.0))
    spec = max(float(mat.get("specular", 0.5)), 0.0)
    rough = _clamp01(mat.get("roughness", 0.5))
    trans = _clamp01(mat.get("transmission", 0.0)) * (1 - metal)
    alpha = _clamp01(mat.get("alpha", 1.0))
    diffuse = (1 - metal) * (1 - trans)
    # POV-Ray's highlight k (N.H)^(1/r) reflects about 8 k r of the light (the lobe's integral),
    # so k = albedo / (8 r) keeps the highlight's energy: Fresnel's F0 = 0.08 x specular for a
    # dielectric, the base colour for a metal (`metallic`: the highlight takes it).
    r = max(rough * rough / 4, 0.0005)
    albedo = 0.08 * spec * (1 - metal) + metal
    native = {"color": clean(base), "ambient": clean(diffuse), "diffuse": clean(diffuse),
              "roughness": clean(r)}
    if albedo > 0:
        native["specular"] = clean(albedo / (8 * r))
    if metal > 0:
        native["metallic"] = clean(metal)
        # A metal mirrors its surroundings tinted by its colour (sharp: the blur is lost).
        native["reflection"] = {"min": clean(metal), "max": clean(metal), "metallic": 1}
    elif spec > 0 or trans > 0:
        # A dielectric reflects by Fresnel's law at its index: the IOR input when it transmits,
        # else the index whose F0 is 0.08 x specular. Cycles blurs a rough surface's reflection
        # until it is hardly seen; the sharp mirror here is faded by (1 - roughness)^2 so a rough
        # surface does not look polished.
        f0 = min(0.08 * spec, 0.99)
        root = math.sqrt(f0)
        ior = float(mat.get("ior", 1.45)) if trans > 0 else (1 + root) / (1 - root)
        if ior > 1:
            native["reflection"] = {"min": 0, "max": clean((1 - rough) ** 2), "fresnel": True}
            native["ior"] = clean(ior)
    if trans > 0:
        native["filter"] = clean(trans)  # the glass tints what it lets through by its colour
    if alpha < 1:
        native["transmit"] = clean(1 - alpha)
    emission = [max(float(c), 0.0) * max(float(mat.get("emission_strength", 1.0)), 0.0)
                for c in list(mat.get("emission", (0.0, 0.0, 0.0)))[:3]]
    texture = mat.get("base_texture")
    if texture:
        # An Image Texture on Base Color, at the mesh's UV map: POV-Ray's uv_mapping image_map
        # (both put v = 0 at the image's bottom row). `color` stays the input's value (previews).
        native["pigment"] = {"pattern": "image_map", "file": texture["file"],
                             "interpolate": int(texture.get("interpolate", 2)),
                             "gamma": 1 if texture.get("linear") else "srgb", "uv_mapping": True}
    if any(e > 0 for e in emission):
        # POV-Ray's emission is scaled by the pigment: emission = Cycles' radiance / base colour
        # (a black channel that emits gets a trace of colour to carry it).
        colour = [max(base[i], 1e-4) if emission[i] > 0 else base[i] for i in range(3)]
        native["color"] = clean(colour)
        native["emission"] = clean([emission[i] / colour[i] if emission[i] > 0 else 0.0
                                    for i in range(3)])
    return native


DEFAULT_NAME = "blender-default"  # objects without a material: Blender's grey
DEFAULT_MATERIAL = {"base_color": (0.8, 0.8, 0.8), "metallic": 0.0, "roughness": 0.5}


def scene(data):
    """The whole native scene from gathered plain data:
      {'width', 'height', 'camera', 'world', 'metaballs': [...], 'meshes': [...], 'lights': [...],
       'materials': {name: principled}, 'antialias'}
    Returns (scene dict, warnings)."""
    warnings = list(data.get("warnings", []))
    width, height = int(data["width"]), int(data["height"])
    doc = {"zeroset": 1,
           "settings": {"width": width, "height": height, "antialias": int(data.get("antialias", 1))}}
    if data.get("camera") is None:
        raise ValueError("the scene has no camera")
    doc["camera"] = camera(data["camera"], width, height)
    world = clean(list(data.get("world", (0.05, 0.05, 0.05)))[:3])
    doc["background"] = world
    doc["ambient_light"] = world
    materials = {DEFAULT_NAME: material(DEFAULT_MATERIAL)}
    gathered = data.get("materials", {})
    for name, principled in gathered.items():
        materials[name] = material(principled)

    def untextured(name):
        """The material for an object without UVs: an image-textured one without its image."""
        if not name or "base_texture" not in gathered.get(name, {}):
            return name
        plain = name + " (no UV map)"
        if plain not in materials:
            materials[plain] = material({k: v for k, v in gathered[name].items()
                                         if k != "base_texture"})
        return plain
    doc["materials"] = materials
    lights = []
    for lt in data.get("lights", []):
        native, warning = light(lt)
        lights.append(native)
        if warning:
            warnings.append(warning)
    doc["lights"] = lights
    objects = []
    for basis, members in metaball_families(data.get("metaballs", [])):
        obj, w = blob_from_family(basis, members)
        warnings.extend(w)
        if obj:
            if "material" in obj:
                obj["material"] = untextured(obj["material"])
            obj.setdefault("material", DEFAULT_NAME)
            objects.append(obj)
    for mesh in data.get("meshes", []):
        obj = {"name": mesh["name"], "mesh": {"file": mesh["file"]},
               "transform": [{"matrix": clean(object_matrix(mesh["matrix"]))}],
               "material": (mesh.get("material") if mesh.get("uv") else
                            untextured(mesh.get("material"))) or DEFAULT_NAME}
        objects.append(obj)
    if not objects:
        raise ValueError("nothing to render: the scene has no metaball or mesh zeroset can draw")
    doc["objects"] = objects
    return doc, warnings


# ---- writing YAML ---------------------------------------------------------------------------

_LINE = 100


def _scalar(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v) if isinstance(v, int) else repr(float(v))
    s = str(v)
    plain = re.fullmatch(r"[A-Za-z_][A-Za-z0-9_.\-/]*", s) and s not in ("true", "false", "null",
                                                                         "yes", "no", "on", "off")
    return s if plain else json.dumps(s)


def _flow(v):
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k}: {_flow(x)}" for k, x in v.items()) + "}"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_flow(x) for x in v) + "]"
    return _scalar(v)


def _block(v, indent, out):
    pad = " " * indent
    if isinstance(v, dict):
        for k, x in v.items():
            flow = _flow(x)
            if not isinstance(x, (dict, list, tuple)) or len(pad) + len(k) + 2 + len(flow) <= _LINE:
                out.append(f"{pad}{k}: {flow}")
            else:
                out.append(f"{pad}{k}:")
                _block(x, indent + 2, out)
    else:
        for x in v:
            flow = _flow(x)
            if not isinstance(x, (dict, list, tuple)) or len(pad) + 2 + len(flow) <= _LINE:
                out.append(f"{pad}- {flow}")
            elif isinstance(x, dict):
                sub = []
                _block(x, indent + 2, sub)
                sub[0] = pad + "- " + sub[0][indent + 2:]
                out.extend(sub)
            else:
                out.append(f"{pad}-")
                _block(x, indent + 2, out)


def yaml_text(doc, header=None):
    """The native scene as YAML: each map or list in flow style when it fits on its line."""
    out = [f"# {line}" for line in (header or [])]
    _block(doc, 0, out)
    return "\n".join(out) + "\n"


# ---- native -> Blender (the import operator) --------------------------------------------------


def _rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return [[1, 0, 0], [0, c, -s], [0, s, c]]


def _rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, 0, s], [0, 1, 0], [-s, 0, c]]


def _rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def rotate_matrix(deg):
    """zeroset's `rotate: [x, y, z]`: about x, then y, then z."""
    ax, ay, az = (math.radians(d) for d in deg)
    return mat_mul(_rot_z(az), mat_mul(_rot_y(ay), _rot_x(ax)))


def transform_matrix(items):
    """A native `transform` list (applied in the order written) as one 4x4 matrix."""
    m = affine([[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]], [0.0, 0.0, 0.0])
    for item in items or []:
        (key, v), = item.items()
        if key == "translate":
            t = affine([[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]], list(v))
        elif key == "rotate":
            t = affine(rotate_matrix(v), [0.0, 0.0, 0.0])
        elif key == "scale":
            s = [v, v, v] if isinstance(v, (int, float)) else list(v)
            t = affine([[s[0], 0, 0], [0, s[1], 0], [0, 0, s[2]]], [0.0, 0.0, 0.0])
        elif key == "matrix":
            t = [[v[0], v[3], v[6], v[9]], [v[1], v[4], v[7], v[10]], [v[2], v[5], v[8], v[11]],
                 [0.0, 0.0, 0.0, 1.0]]
        else:
            raise ValueError(f"unknown transform '{key}'")
        m = mat_mul(t, m)
    return m


def blender_matrix(native4):
    """Native local -> native world as Blender's matrix_world (local -> Blender world)."""
    a4 = affine(AXES, [0.0, 0.0, 0.0])
    return mat_mul(a4, native4)


def mat3_to_quat(r):
    """A rotation matrix as Blender's (w, x, y, z) quaternion (Shepperd's method)."""
    tr = r[0][0] + r[1][1] + r[2][2]
    if tr > 0:
        s = 2 * math.sqrt(tr + 1)
        q = (s / 4, (r[2][1] - r[1][2]) / s, (r[0][2] - r[2][0]) / s, (r[1][0] - r[0][1]) / s)
    elif r[0][0] > r[1][1] and r[0][0] > r[2][2]:
        s = 2 * math.sqrt(1 + r[0][0] - r[1][1] - r[2][2])
        q = ((r[2][1] - r[1][2]) / s, s / 4, (r[0][1] + r[1][0]) / s, (r[0][2] + r[2][0]) / s)
    elif r[1][1] > r[2][2]:
        s = 2 * math.sqrt(1 + r[1][1] - r[0][0] - r[2][2])
        q = ((r[0][2] - r[2][0]) / s, (r[0][1] + r[1][0]) / s, s / 4, (r[1][2] + r[2][1]) / s)
    else:
        s = 2 * math.sqrt(1 + r[2][2] - r[0][0] - r[1][1])
        q = ((r[1][0] - r[0][1]) / s, (r[0][2] + r[2][0]) / s, (r[1][2] + r[2][1]) / s, s / 4)
    return q if q[0] >= 0 else tuple(-c for c in q)


def _x_to(d):
    """The shortest rotation taking +x to the unit vector d, as a quaternion."""
    x = [1.0, 0.0, 0.0]
    dot = max(-1.0, min(1.0, d[0]))
    if dot < -1 + 1e-12:
        return (0.0, 0.0, 0.0, 1.0)  # half a turn about z
    axis = [x[1] * d[2] - x[2] * d[1], x[2] * d[0] - x[0] * d[2], x[0] * d[1] - x[1] * d[0]]
    w = 1 + dot
    n = math.sqrt(w * w + sum(a * a for a in axis))
    return (w / n, axis[0] / n, axis[1] / n, axis[2] / n)


BLENDER_THRESHOLD_MAX = 5.0  # MetaBall.threshold's range in Blender


def metaball_from_blob(obj):
    """A native blob object that Blender can hold exactly as an editable metaball: its kernel is
    Blender's, it sums, and every component is an element type Blender has with a stiffness it
    accepts. Returns ({'name', 'matrix', 'threshold', 'elements'}, None) or (None, reason)."""
    b = obj.get("blob")
    if b is None:
        return None, "not a blob"
    if b.get("kernel", "pov") != "blender":
        return None, f"its kernel is '{b.get('kernel', 'pov')}', not Blender's"
    if b.get("blend", "sum") != "sum":
        return None, f"it blends by '{b['blend']}', Blender sums"
    if "generate" in b or "animate" in b:
        return None, "it is generated or animated"
    threshold = b.get("threshold", 0.6)
    if not 0 < threshold <= BLENDER_THRESHOLD_MAX:
        return None, f"threshold {threshold} is outside Blender's range (0, 5]"
    elements = []
    for c in b.get("components", []):
        strength = c.get("strength", 2.0)
        if abs(strength) > STIFFNESS_MAX:
            return None, f"a strength of {strength} is beyond Blender's stiffness limit 10"
        el = {"radius": c.get("radius", 2.0), "stiffness": abs(strength),
              "use_negative": strength < 0, "rotation": (1.0, 0.0, 0.0, 0.0),
              "size_x": 1.0, "size_y": 1.0, "size_z": 1.0}
        rot = mat3_to_quat(rotate_matrix(c.get("rotate", [0, 0, 0])))
        size = list(c.get("size", [1.0, 1.0, 1.0]))
        if "point" in c:
            el.update(type="BALL", co=list(c["point"]))
        elif "segment" in c:
            a, e = c["segment"]
            d = [e[i] - a[i] for i in range(3)]
            half = math.sqrt(sum(x * x for x in d)) / 2
            el.update(type="CAPSULE", co=[(a[i] + e[i]) / 2 for i in range(3)], size_x=half,
                      rotation=_x_to([x / (2 * half) for x in d]))
        elif "ellipsoid" in c:
            el.update(type="ELLIPSOID", co=list(c["ellipsoid"]), rotation=rot,
                      size_x=size[0], size_y=size[1], size_z=size[2])
        elif "plane" in c:
            el.update(type="PLANE", co=list(c["plane"]), rotation=rot, size_x=size[0],
                      size_y=size[1])
        elif "cube" in c:
            el.update(type="CUBE", co=list(c["cube"]), rotation=rot, size_x=size[0],
                      size_y=size[1], size_z=size[2])
        else:
            return None, "it has a component type Blender has no element for (triangle)"
        elements.append(el)
    if not elements:
        return None, "it has no components"
    return {"name": obj.get("name", "Mball"), "threshold": threshold, "elements": elements,
            "matrix": blender_matrix(transform_matrix(obj.get("transform"))),
            "material": obj.get("material")}, None


def read_ply(path):
    """Vertices and faces of a PLY file (ASCII or binary little-endian; as `zeroset mesh`
    writes): (list of (x, y, z), list of index tuples)."""
    with open(path, "rb") as f:
        raw = f.read()
    end = raw.find(b"end_header")
    if not raw.startswith(b"ply") or end < 0:
        raise ValueError(f"{path}: not a PLY file")
    body = raw[raw.index(b"\n", end) + 1:]
    fmt, elements = None, []
    for line in raw[:end].decode("ascii", "replace").splitlines():
        w = line.split()
        if not w:
            continue
        if w[0] == "format":
            fmt = w[1]
        elif w[0] == "element":
            elements.append([w[1], int(w[2]), []])
        elif w[0] == "property":
            elements[-1][2].append(w[1:])
    types = {"char": "b", "int8": "b", "uchar": "B", "uint8": "B", "short": "h", "int16": "h",
             "ushort": "H", "uint16": "H", "int": "i", "int32": "i", "uint": "I", "uint32": "I",
             "float": "f", "float32": "f", "double": "d", "float64": "d"}
    if fmt == "binary_little_endian" and _fast_triangles(elements):
        fast = _read_triangles_fast(elements, body)
        if fast:
            return fast
    if fmt == "ascii":
        tokens = body.split()
        cursor = [0]

        def value(kind):
            cursor[0] += 1
            text = tokens[cursor[0] - 1]
            return float(text) if types[kind] in "fd" else int(text)
    elif fmt == "binary_little_endian":
        cursor = [0]

        def value(kind):
            v = struct.unpack_from("<" + types[kind], body, cursor[0])[0]
            cursor[0] += struct.calcsize(types[kind])
            return v
    else:
        raise ValueError(f"{path}: PLY format '{fmt}' is not read here")
    verts, faces = [], []
    for name, count, props in elements:
        for _ in range(count):
            vals = {}
            for p in props:
                if p[0] == "list":
                    n = value(p[1])
                    vals[p[-1]] = [value(p[2]) for _ in range(n)]
                else:
                    vals[p[-1]] = value(p[0])
            _store(name, vals, verts, faces)
    return verts, faces


def _read_triangles_fast(elements, body):
    """The common layout (float x y z [more floats], triangles as uchar 3 + int32 x 3) read in
    bulk, so that a million triangles take a second, not a minute; None if a face is not a
    triangle."""
    (_, nv, vprops), (_, nf, _) = elements
    stride = len(vprops)
    flat = array.array("f")
    flat.frombytes(body[:4 * stride * nv])
    names = [p[-1] for p in vprops]
    ix, iy, iz = names.index("x"), names.index("y"), names.index("z")
    fb = body[4 * stride * nv:4 * stride * nv + 13 * nf]
    if len(fb) != 13 * nf or fb[0::13].count(3) != nf:
        return None
    idx = bytearray(12 * nf)
    for k in range(12):
        idx[k::12] = fb[1 + k::13]
    ints = array.array("i")
    ints.frombytes(bytes(idx))
    return (list(zip(flat[ix::stride], flat[iy::stride], flat[iz::stride])),
            list(zip(ints[0::3], ints[1::3], ints[2::3])))


def _fast_triangles(elements):
    if [e[0] for e in elements] != ["vertex", "face"]:
        return False
    vprops, fprops = elements[0][2], elements[1][2]
    return (all(p[0] in ("float", "float32") for p in vprops) and len(fprops) == 1
            and fprops[0][0] == "list" and fprops[0][1] in ("uchar", "uint8")
            and fprops[0][2] in ("int", "int32", "uint", "uint32"))


def _store(name, vals, verts, faces):
    if name == "vertex":
        verts.append((vals["x"], vals["y"], vals["z"]))
    elif name == "face":
        faces.append(tuple(vals.get("vertex_indices", vals.get("vertex_index", []))))


def mesh_to_blender(verts, faces):
    """A mesh in native world coordinates as Blender world coordinates: the axis swap mirrors, so
    the faces' winding is reversed to keep their normals pointing the same way."""
    return [to_native_point(v) for v in verts], [tuple(reversed(f)) for f in faces]
