"""Unit tests of the add-on's pure modules (convert.py, runner.py) with the system Python, no Blender.

The metaball tests evaluate Blender's density function (Blender's mball_tessellate: the point
in the element's frame basis^-1 * object * translate(co) * rotate(quat), clamped per type, then
s (1 - r^2/R^2)^3) and the native component's field (docs/scene-format.md, "Metaballs") at random
points: the conversion is right when the two agree.

Run: PYTHONPATH=blender/zeroset_blender python3 -m unittest tests/blender/test_convert.py
"""

import math
import os
import random
import stat
import struct
import tempfile
import time
import unittest

import convert as cv
import runner


def blender_density(el, elem_matrix, p):
    """Blender's field of one element at p (basis space); elem_matrix: element -> basis."""
    v = cv.mat_vec(cv.linear(cv.inverse_affine(elem_matrix)), p)
    t = cv.mat_vec(cv.linear(cv.inverse_affine(elem_matrix)), cv.translation(elem_matrix))
    v = [v[i] - t[i] for i in range(3)]

    def clamp(x, e):
        return x - e if x > e else x + e if x < -e else 0.0

    kind = el["type"]
    if kind == "CUBE":
        v[2] = clamp(v[2], el["size_z"])
    if kind in ("CUBE", "PLANE"):
        v[1] = clamp(v[1], el["size_y"])
    if kind in ("CUBE", "PLANE", "CAPSULE"):
        v[0] = clamp(v[0], el["size_x"])
    if kind == "ELLIPSOID":
        v = [v[0] / el["size_x"], v[1] / el["size_y"], v[2] / el["size_z"]]
    d = 1 - sum(c * c for c in v) / el["radius"] ** 2
    s = min(el["stiffness"], 10.0) * (-1 if el.get("use_negative") else 1)
    return 0.0 if d < 0 else s * d ** 3


def native_density(c, p):
    """The native blob component's field at p, from its written form."""
    if "point" in c:
        r2 = sum((p[i] - c["point"][i]) ** 2 for i in range(3))
    elif "segment" in c:
        a, b = c["segment"]
        ab = [b[i] - a[i] for i in range(3)]
        t = sum((p[i] - a[i]) * ab[i] for i in range(3)) / sum(x * x for x in ab)
        t = max(0.0, min(1.0, t))
        r2 = sum((p[i] - a[i] - t * ab[i]) ** 2 for i in range(3))
    else:
        key = next(k for k in ("ellipsoid", "plane", "cube") if k in c)
        rot = cv.rotate_matrix(c.get("rotate", [0, 0, 0]))
        q = cv.mat_vec(cv.transpose(rot), [p[i] - c[key][i] for i in range(3)])
        size = list(c["size"]) + [0.0] * (3 - len(c["size"]))
        if key == "ellipsoid":
            q = [q[i] / size[i] for i in range(3)]
        else:
            n = 2 if key == "plane" else 3
            q = [max(abs(q[i]) - size[i], 0.0) if i < n else q[i] for i in range(3)]
        r2 = sum(x * x for x in q)
    d = 1 - r2 / c["radius"] ** 2
    return 0.0 if d < 0 else c["strength"] * d ** 3


def random_quat(rng):
    q = [rng.gauss(0, 1) for _ in range(4)]
    n = math.sqrt(sum(x * x for x in q))
    return tuple(x / n for x in q)


def random_rigid(rng, scale=1.0):
    r = cv.quat_to_mat3(random_quat(rng))
    return cv.affine([[r[i][j] * scale for j in range(3)] for i in range(3)],
                     [rng.uniform(-2, 2) for _ in range(3)])


def random_element(rng, kind):
    return {"type": kind, "co": [rng.uniform(-1, 1) for _ in range(3)],
            "rotation": random_quat(rng), "radius": rng.uniform(0.5, 2.0),
            "stiffness": rng.uniform(0.5, 12.0), "use_negative": rng.random() < 0.3,
            "size_x": rng.uniform(0.1, 1.5), "size_y": rng.uniform(0.1, 1.5),
            "size_z": rng.uniform(0.1, 1.5)}


class MetaballTest(unittest.TestCase):
    KINDS = ("BALL", "CAPSULE", "ELLIPSOID", "PLANE", "CUBE")

    def check(self, rel, kinds, rng, tol=1e-6):
        for kind in kinds:
            el = random_element(rng, kind)
            comp, warning = cv.element_component(el, rel, "Mball")
            self.assertIsNone(warning, kind)
            elem = cv.mat_mul(rel, cv.affine(cv.quat_to_mat3(el["rotation"]), el["co"]))
            peak = min(el["stiffness"], 10)
            for _ in range(300):
                p = [cv.translation(elem)[i] + rng.uniform(-3, 3) for i in range(3)]
                want = blender_density(el, elem, p)
                got = native_density(comp, p)
                # The written numbers are single-precision, as Blender holds them.
                self.assertAlmostEqual(got, want, delta=tol * peak, msg=f"{kind} at {p}")

    def test_every_element_type_in_the_basis(self):
        rng = random.Random(1)
        for _ in range(20):
            self.check(cv.affine([[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]], [0, 0, 0]), self.KINDS, rng)

    def test_members_moved_turned_and_scaled_uniformly(self):
        rng = random.Random(2)
        for _ in range(20):
            self.check(random_rigid(rng, rng.uniform(0.5, 2.0)), self.KINDS, rng)

    def test_balls_and_ellipsoids_under_uneven_scale_become_ellipsoids(self):
        rng = random.Random(3)
        for _ in range(20):
            rel = cv.mat_mul(random_rigid(rng), cv.affine(
                [[rng.uniform(0.4, 2), 0, 0], [0, rng.uniform(0.4, 2), 0], [0, 0, rng.uniform(0.4, 2)]],
                [0, 0, 0]))
            self.check(cv.mat_mul(rel, random_rigid(rng)), ("BALL", "ELLIPSOID"), rng)

    def test_capsule_under_uneven_scale_is_left_out_with_a_warning(self):
        rel = cv.affine([[2.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]], [0, 0, 0])
        comp, warning = cv.element_component(random_element(random.Random(4), "CAPSULE"), rel, "M")
        self.assertIsNone(comp)
        self.assertIn("unevenly", warning)

    def test_hidden_and_zero_stiffness_elements_contribute_nothing(self):
        ident = cv.affine([[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]], [0, 0, 0])
        el = random_element(random.Random(5), "BALL")
        self.assertEqual(cv.element_component(dict(el, hide=True), ident, "M"), (None, None))
        self.assertEqual(cv.element_component(dict(el, stiffness=0.0), ident, "M"), (None, None))

    def test_family_rule(self):
        self.assertEqual(cv.family_name("Mball"), ("Mball", 0))
        self.assertEqual(cv.family_name("Mball.001"), ("Mball", 1))
        self.assertEqual(cv.family_name("Mball.foo"), ("Mball.foo", 0))
        self.assertEqual(cv.family_name("Mball_001"), ("Mball_001", 0))
        obs = [{"name": n} for n in ("Mball.002", "Other", "Mball.001", "Mball.foo")]
        fams = cv.metaball_families(obs)
        self.assertEqual([(b["name"], [m["name"] for m in ms]) for b, ms in fams],
                         [("Mball.001", ["Mball.001", "Mball.002"]), ("Other", ["Other"]),
                          ("Mball.foo", ["Mball.foo"])])

    def test_family_becomes_one_blob_in_the_basis_frame(self):
        rng = random.Random(6)
        basis_m = random_rigid(rng, 1.5)
        member_m = random_rigid(rng, 0.8)
        basis = {"name": "M", "matrix": basis_m, "threshold": 0.6,
                 "elements": [random_element(rng, "BALL")]}
        member = {"name": "M.001", "matrix": member_m, "threshold": 0.6,
                  "elements": [random_element(rng, "CUBE")]}
        obj, warnings = cv.blob_from_family(basis, [basis, member])
        self.assertEqual(warnings, [])
        self.assertEqual(obj["blob"]["kernel"], "blender")
        self.assertEqual(len(obj["blob"]["components"]), 2)
        # Native world = AXES * basis matrix * component space.
        m = cv.transform_matrix(obj["transform"])
        want = cv.mat_mul(cv.affine(cv.AXES, [0, 0, 0]), basis_m)
        for i in range(3):
            for j in range(4):
                self.assertAlmostEqual(m[i][j], want[i][j], places=6)


class AxesAndRotationTest(unittest.TestCase):
    def test_axes_swap_is_its_own_inverse_and_mirrors(self):
        self.assertEqual(cv.to_native_point([1, 2, 3]), [1, 3, 2])
        self.assertEqual(cv.det3(cv.AXES), -1)

    def test_euler_matches_rotate(self):
        rng = random.Random(7)
        for _ in range(200):
            r = cv.quat_to_mat3(random_quat(rng))
            back = cv.rotate_matrix(cv.euler_xyz_degrees(r))
            for i in range(3):
                for j in range(3):
                    self.assertAlmostEqual(back[i][j], r[i][j], places=9)
            q = cv.mat3_to_quat(r)
            r2 = cv.quat_to_mat3(q)
            for i in range(3):
                for j in range(3):
                    self.assertAlmostEqual(r2[i][j], r[i][j], places=9)

    def test_import_matrix_inverts_export_matrix(self):
        rng = random.Random(8)
        m = random_rigid(rng, 1.7)
        back = cv.blender_matrix(cv.transform_matrix([{"matrix": cv.object_matrix(m)}]))
        for i in range(4):
            for j in range(4):
                self.assertAlmostEqual(back[i][j], m[i][j], places=12)

    def test_clean_writes_the_shortest_single_precision_decimal(self):
        f32 = struct.unpack("<f", struct.pack("<f", 0.3))[0]
        self.assertEqual(cv.clean(f32), 0.3)
        self.assertEqual(cv.clean([0.0, -0.0, 2.5]), [0.0, 0.0, 2.5])


class ImportTest(unittest.TestCase):
    def test_blender_blob_round_trips_through_metaball_records(self):
        rng = random.Random(9)
        ident = cv.affine([[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]], [0, 0, 0])
        basis = {"name": "M", "matrix": random_rigid(rng), "threshold": 0.7,
                 "elements": [random_element(rng, k) for k in MetaballTest.KINDS]}
        for el in basis["elements"]:
            el["stiffness"] = min(el["stiffness"], 10)
        obj, _ = cv.blob_from_family(basis, [basis])
        ball, reason = cv.metaball_from_blob(obj)
        self.assertIsNone(reason)
        again, _ = cv.blob_from_family(dict(ball, name="M"), [dict(ball, name="M")])
        for c1, c2 in zip(obj["blob"]["components"], again["blob"]["components"]):
            for _ in range(50):
                p = [rng.uniform(-3, 3) for _ in range(3)]
                self.assertAlmostEqual(native_density(c1, p), native_density(c2, p), delta=1e-5)
        self.assertIsNotNone(ident)

    def test_other_blobs_are_meshed(self):
        self.assertIn("kernel", cv.metaball_from_blob({"blob": {"kernel": "pov"}})[1])
        self.assertIn("strength", cv.metaball_from_blob(
            {"blob": {"kernel": "blender", "components": [{"point": [0, 0, 0], "strength": 20}]}})[1])
        self.assertIsNone(cv.metaball_from_blob({"sphere": {}})[0])

    def test_read_ply_ascii_and_binary(self):
        with tempfile.TemporaryDirectory() as d:
            a = os.path.join(d, "a.ply")
            with open(a, "w") as f:
                f.write("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                        "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                        "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
            b = os.path.join(d, "b.ply")
            with open(b, "wb") as f:
                f.write(b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\n"
                        b"property double y\nproperty double z\nelement face 1\n"
                        b"property list uchar uint vertex_indices\nend_header\n")
                f.write(struct.pack("<9d", 0, 0, 0, 1, 0, 0, 0, 1, 0))
                f.write(struct.pack("<B3I", 3, 0, 1, 2))
            for path in (a, b):
                verts, faces = cv.read_ply(path)
                self.assertEqual(verts, [(0, 0, 0), (1, 0, 0), (0, 1, 0)])
                self.assertEqual(faces, [(0, 1, 2)])
            bv, bf = cv.mesh_to_blender(verts, faces)
            self.assertEqual(bv[2], [0, 0, 1])
            self.assertEqual(bf, [(2, 1, 0)])


def native_falloff(light, d):
    """What a native light's colour is scaled by at distance d (POV-Ray's fade)."""
    fd, fp = light.get("fade_distance", 0), light.get("fade_power", 0)
    return 2 / (1 + (d / fd) ** fp) if fd and fp else 1.0


class LightMaterialTest(unittest.TestCase):
    # Each native light must shed, as albedo x colour x cos, what Cycles' light sheds on a diffuse
    # surface, albedo / pi x irradiance (the end-to-end check against Cycles is in addon_test.py).
    IDENTITY = [[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]

    def test_point_light_is_inverse_square_as_a_sphere(self):
        m = cv.affine(self.IDENTITY, [1, 2, 3])
        for r in (0.0, 0.25, 1.0):
            native, warning = cv.light({"name": "L", "type": "POINT", "matrix": m,
                                        "energy": 1000, "shadow_soft_size": r})
            self.assertIsNone(warning)
            self.assertEqual(native["position"], [1.0, 3.0, 2.0])  # Blender +z = native +y
            for d in (0.5, 1.0, 3.0, 40.0):
                shed = native["color"][0] * native_falloff(native, d)
                irradiance = 1000 / (4 * math.pi * (d * d + max(r, cv.POINT_FADE_MIN) ** 2))
                self.assertAlmostEqual(shed / (irradiance / math.pi), 1.0, places=6)
            self.assertEqual("area_light" in native, r > 0)
            if r > 0:
                a = native["area_light"]
                self.assertTrue(a["circular"] and a["orient"])
                self.assertAlmostEqual(math.hypot(*a["axis1"]), 2 * r, places=6)

    def test_spot_cone_and_blend(self):
        # Pointing down (-z): Blender's default orientation.
        m = cv.affine(self.IDENTITY, [0, 0, 5])
        native, _ = cv.light({"name": "S", "type": "SPOT", "matrix": m, "energy": 500,
                              "shadow_soft_size": 0, "spot_size": math.radians(60),
                              "spot_blend": 0.4})
        self.assertEqual(native["type"], "spotlight")
        self.assertEqual(native["tightness"], 1)  # Cycles' spot keeps the cosine
        self.assertAlmostEqual(native["falloff"], 30.0, places=4)
        half = math.radians(30)
        self.assertAlmostEqual(math.cos(math.radians(native["radius"])),
                               math.cos(half) + (1 - math.cos(half)) * 0.4, places=6)
        self.assertEqual(native["point_at"], [0.0, 4.0, 0.0])

    def test_sun_is_parallel_with_its_angle(self):
        m = cv.affine(self.IDENTITY, [0, 0, 0])
        native, warning = cv.light({"name": "S", "type": "SUN", "matrix": m, "energy": 3,
                                    "angle": math.radians(10)})
        self.assertIsNone(warning)
        self.assertTrue(native["parallel"])
        self.assertEqual(native["position"], [0.0, cv.SUN_DISTANCE, 0.0])
        self.assertEqual(native["point_at"], [0.0, 0.0, 0.0])
        self.assertAlmostEqual(native["color"][0], 3 / math.pi, places=6)
        width = math.hypot(*native["area_light"]["axis1"])
        self.assertAlmostEqual(width / (2 * cv.SUN_DISTANCE), math.tan(math.radians(5)), places=6)
        self.assertNotIn("area_light", cv.light({"name": "S", "type": "SUN", "matrix": m,
                                                 "energy": 3, "angle": 0})[0])

    def test_area_light_shapes(self):
        m = cv.affine([[2.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]], [0, 0, 4])  # scaled 2 along x
        for shape, circular, area in (("SQUARE", False, 2.0 * 1.0), ("RECTANGLE", False, 2.0 * 3),
                                      ("DISK", True, math.pi / 4 * 2.0), ("ELLIPSE", True,
                                                                        math.pi / 4 * 2.0 * 3)):
            native, warning = cv.light({"name": "A", "type": "AREA", "matrix": m, "energy": 300,
                                        "shape": shape, "size": 1.0, "size_y": 3.0})
            self.assertIsNone(warning)
            a = native["area_light"]
            self.assertEqual(a["circular"], circular, shape)
            self.assertEqual(a["axis1"], [2.0, 0.0, 0.0])
            self.assertEqual(a["axis2"], [0.0, 0.0, 3.0 if shape in ("RECTANGLE", "ELLIPSE")
                                          else 1.0])
            self.assertEqual((native["type"], native["radius"], native["falloff"],
                              native["tightness"]), ("spotlight", 90, 90, 1))
            # From afar, on its axis: Cycles' P / (4 d^2) irradiance.
            d = 1e3
            shed = native["color"][0] * native_falloff(native, d)
            self.assertAlmostEqual(shed / (300 / (4 * d * d) / math.pi), 1.0, places=5)
            self.assertAlmostEqual(native["fade_distance"], math.sqrt(area / math.pi) / 2,
                                   places=6)
        _, warning = cv.light({"name": "A", "type": "AREA", "matrix": m, "energy": 300,
                               "spread": 1.0})
        self.assertIn("spread", warning)

    def test_principled_metal(self):
        m = cv.material({"base_color": (1.0, 0.77, 0.34), "metallic": 1.0, "roughness": 0.2})
        self.assertEqual(m["diffuse"], 0.0)
        self.assertEqual(m["metallic"], 1.0)
        self.assertEqual(m["reflection"], {"min": 1.0, "max": 1.0, "metallic": 1})  # tinted: gold
        self.assertAlmostEqual(m["roughness"], 0.01)
        self.assertAlmostEqual(m["specular"] * 8 * m["roughness"], 1.0, places=5)

    def test_principled_dielectric_glass_alpha_emission(self):
        m = cv.material({"base_color": (0.8, 0.8, 0.8)})  # Blender's default Principled BSDF
        self.assertAlmostEqual(m["specular"] * 8 * m["roughness"], 0.04, places=6)
        self.assertEqual(m["reflection"], {"min": 0, "max": 0.25, "fresnel": True})  # rough 0.5
        self.assertAlmostEqual(((m["ior"] - 1) / (m["ior"] + 1)) ** 2, 0.04, places=6)
        self.assertNotIn("filter", m)
        glass = cv.material({"base_color": (0.9, 1.0, 0.9), "transmission": 1.0, "ior": 1.5,
                             "roughness": 0.0})
        self.assertEqual((glass["filter"], glass["ior"], glass["diffuse"]), (1.0, 1.5, 0.0))
        self.assertAlmostEqual(cv.material({"alpha": 0.25})["transmit"], 0.75)
        textured = cv.material({"base_texture": {"file": "/x/grid.png", "interpolate": 0,
                                                 "linear": False}})
        self.assertEqual(textured["pigment"], {"pattern": "image_map", "file": "/x/grid.png",
                                               "interpolate": 0, "gamma": "srgb",
                                               "uv_mapping": True})
        lamp = cv.material({"base_color": (0.5, 0.0, 1.0), "emission": (1.0, 0.5, 0.0),
                            "emission_strength": 4.0})
        radiance = [lamp["color"][i] * lamp["emission"][i] for i in range(3)]
        for got, want in zip(radiance, (4.0, 2.0, 0.0)):
            self.assertAlmostEqual(got, want, places=5)


class TextureTest(unittest.TestCase):
    def test_objects_without_uvs_get_the_material_without_its_image(self):
        ident = [[1.0, 0, 0, 0], [0, 1.0, 0, 0], [0, 0, 1.0, 0], [0, 0, 0, 1.0]]
        cam = {"type": "PERSP", "matrix": ident, "lens": 50}
        data = {"width": 4, "height": 3, "camera": cam, "lights": [],
                "materials": {"T": {"base_color": (0.2, 0.3, 0.4),
                                    "base_texture": {"file": "/x/g.png"}}},
                "meshes": [{"name": "a", "file": "a.ply", "matrix": ident, "material": "T",
                            "uv": True},
                           {"name": "b", "file": "b.ply", "matrix": ident, "material": "T",
                            "uv": False}]}
        doc, _ = cv.scene(data)
        a, b = doc["objects"]
        self.assertEqual(a["material"], "T")
        self.assertIn("pigment", doc["materials"]["T"])
        self.assertNotIn("pigment", doc["materials"][b["material"]])
        self.assertEqual(doc["materials"][b["material"]]["color"], [0.2, 0.3, 0.4])


class RunnerTest(unittest.TestCase):
    def fake(self, d, body):
        path = os.path.join(d, "zeroset")
        with open(path, "w") as f:
            f.write("#!/bin/sh\n" + body)
        os.chmod(path, os.stat(path).st_mode | stat.S_IEXEC)
        return path

    def test_progress_lines_are_streamed_and_failures_raise(self):
        with tempfile.TemporaryDirectory() as d:
            exe = self.fake(d, "echo 'progress 1 2' >&2; echo 'progress 2 2' >&2\n"
                               "echo 'zeroset: error: x.yaml:3:4: bad' >&2; exit 1\n")
            seen = []
            with self.assertRaises(runner.ZerosetError) as e:
                runner.run([exe], on_progress=lambda a, b: seen.append((a, b)))
            self.assertEqual(seen, [(1, 2), (2, 2)])
            self.assertIn("x.yaml:3:4", str(e.exception))

    def test_cancel_kills_the_process(self):
        with tempfile.TemporaryDirectory() as d:
            exe = self.fake(d, "sleep 30\n")
            start = time.monotonic()
            self.assertIsNone(runner.run([exe], should_stop=lambda: time.monotonic() - start > 0.3))
            self.assertLess(time.monotonic() - start, 10)

    def test_missing_executable_is_a_clear_error(self):
        with self.assertRaises(runner.ZerosetError) as e:
            runner.find_executable("/nonexistent/zeroset")
        self.assertIn("preferences", str(e.exception))


if __name__ == "__main__":
    unittest.main()
