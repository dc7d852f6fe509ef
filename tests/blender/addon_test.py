"""End-to-end tests of the Blender add-on with Debian's headless Blender 3.4 (run by ctest):
the zip installs and enables in --factory-startup mode; the test scene (tests/blender/build_scene.py:
every metaball element type, a mesh with a modifier, a camera, four lights) renders through the
ZEROSET engine from the command line and equals `zeroset render` of the exported YAML; border
renders are windows of the full render; the camera frames points as Blender's own projection
does; export -> import -> export round trips; a failing or missing zeroset is an error with a
non-zero exit and no image; unsupported objects are left out with one warning each; the POV-Ray
export passes `zeroset compare`.

Usage: python3 addon_test.py ZIP ZEROSET_EXE WORKDIR [AddonTest.test_...]  (exit 77: no Blender)
"""

import json
import os
import shutil
import subprocess
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ZIP, ZEROSET, WORK = (os.path.abspath(a) for a in sys.argv[1:4])
BLENDER = shutil.which("blender")
ENV = dict(os.environ, HOME=os.path.join(WORK, "home"),
           PATH=os.path.dirname(ZEROSET) + os.pathsep + os.environ.get("PATH", ""))


def blender(*args, env=None, check=True):
    p = subprocess.run([BLENDER, "-b", *args], env=env or ENV, capture_output=True, text=True,
                       timeout=300)
    if check and p.returncode != 0:
        raise AssertionError(f"blender {' '.join(args)} failed ({p.returncode}):\n"
                             f"{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
    return p


def python_expr(blend, code, *extra, env=None, check=True):
    """Runs code inside Blender (add-on enabled) on the .blend; exits 1 on an exception."""
    script = os.path.join(WORK, "expr.py")
    with open(script, "w") as f:
        f.write("import bpy, sys, json, os\n" + code)
    args = ([blend] if blend else []) + ["--addons", "zeroset_blender", *extra,
                                         "--python-exit-code", "1", "--python", script]
    return blender(*args, env=env, check=check)


def idiff(a, b):
    """Every channel of every pixel equal (OpenImageIO's idiff)."""
    p = subprocess.run(["idiff", "-fail", "0", "-failpercent", "0", "-warn", "0", a, b],
                       capture_output=True, text=True)
    return p.returncode == 0, p.stdout


class AddonTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(WORK, ignore_errors=True)
        os.makedirs(ENV["HOME"])
        cls.blend = os.path.join(WORK, "scene.blend")
        blender("--factory-startup", "--python", os.path.join(HERE, "build_scene.py"), "--",
                cls.blend)
        # Install from the zip as a user would (Preferences > Add-ons > Install), into the scratch
        # HOME, and check that it enables and registers in factory-startup mode.
        p = blender("--factory-startup", "--python-exit-code", "1", "--python-expr", f"""
import bpy, addon_utils
bpy.ops.preferences.addon_install(filepath={ZIP!r}, overwrite=True)
bpy.ops.preferences.addon_enable(module="zeroset_blender")
assert addon_utils.check("zeroset_blender")[1], "not enabled"
engines = {{c.bl_idname for c in bpy.types.RenderEngine.__subclasses__()}}
assert "ZEROSET" in engines, engines
assert hasattr(bpy.ops.export_scene, "zeroset") and hasattr(bpy.ops.import_scene, "zeroset")
print("ADDON-OK")
""")
        assert "ADDON-OK" in p.stdout, p.stdout

    def render_cli(self, name, *extra, blend=None):
        """`blender -b scene.blend --addons zeroset_blender -E ZEROSET -f 1` (multilayer EXR)."""
        out = os.path.join(WORK, name + "_")
        p = blender(blend or self.blend, "--addons", "zeroset_blender", *extra, "-E", "ZEROSET",
                    "-o", out + "####", "-F", "OPEN_EXR_MULTILAYER", "-f", "1", check=False)
        return p, out + "0001.exr"

    def export_yaml(self, path, blend=None):
        python_expr(blend or self.blend, f"bpy.ops.export_scene.zeroset(filepath={path!r})\n")
        self.assertTrue(os.path.isfile(path))

    def test_engine_render_equals_zeroset_render_of_the_export(self):
        p, exr = self.render_cli("engine")
        self.assertEqual(p.returncode, 0, p.stdout[-2000:])
        self.assertTrue(os.path.isfile(exr))
        yaml_path = os.path.join(WORK, "export", "scene.yaml")
        os.makedirs(os.path.dirname(yaml_path), exist_ok=True)
        self.export_yaml(yaml_path)
        direct = os.path.join(WORK, "direct.exr")
        subprocess.run([ZEROSET, "render", yaml_path, "-o", direct, "--exr-layout", "blender",
                        "-q"], check=True)
        same, log = idiff(exr, direct)
        self.assertTrue(same, log)
        # Combined, Depth and Normal are there, and something was hit.
        info = subprocess.run(["oiiotool", "--info", "-v", exr], capture_output=True, text=True)
        for ch in ("ViewLayer.Combined.A", "ViewLayer.Depth.Z", "ViewLayer.Normal.X"):
            self.assertIn(ch, info.stdout)
        stats = subprocess.run(["oiiotool", exr, "--ch", "ViewLayer.Combined.A", "--printstats"],
                               capture_output=True, text=True).stdout
        self.assertIn("Stats Max: 1.0", stats)

    def test_lights_shed_what_cycles_lights_shed(self):
        # Each light type on Blender's default material (tests/blender/light_match.py): the mean
        # colour over covered pixels is within 5% of Cycles' (direct light only) in every channel.
        out = os.path.join(WORK, "lights")
        p = blender("--factory-startup", "--addons", "zeroset_blender", "--python-exit-code", "1",
                    "--python", os.path.join(HERE, "light_match.py"), "--", out, "64")
        line = next(ln for ln in p.stdout.splitlines() if ln.startswith("RESULT "))
        results = json.loads(line[len("RESULT "):])
        self.assertEqual(len(results), 9)
        for name, row in results.items():
            for k in range(3):
                ratio = row["zeroset"][k] / row["cycles"][k]
                self.assertLess(abs(ratio - 1), 0.05, f"{name}: {row}")
            # The same pixels are covered (the floor and the sphere fill the frame but its top).
            self.assertLess(abs(row["zeroset_pixels"] - row["cycles_pixels"]), 0.02 * 19200, name)

    def test_image_texture_follows_the_uv_map(self):
        # An Image Texture on Base Color (tests/blender/texture_match.py): per pixel within 8% of
        # Cycles' on average in every channel; the same scene with the image upside down is off
        # by more than 100% in green and blue, so the measure sees a wrong mapping.
        out = os.path.join(WORK, "texture")
        p = blender("--factory-startup", "--addons", "zeroset_blender", "--python-exit-code", "1",
                    "--python", os.path.join(HERE, "texture_match.py"), "--", out)
        line = next(ln for ln in p.stdout.splitlines() if ln.startswith("RESULT "))
        result = json.loads(line[len("RESULT "):])
        self.assertGreater(result["pixels"], 15000)
        for k, d in enumerate(result["relative_difference"]):
            self.assertLess(d, 0.08, f"channel {k}: {result}")

    def test_border_render_is_a_window_of_the_full_render(self):
        full = os.path.join(WORK, "full.exr")
        python_expr(self.blend, f"""
sc = bpy.context.scene
sc.render.engine = "ZEROSET"
sc.render.image_settings.file_format = "OPEN_EXR_MULTILAYER"
sc.render.image_settings.color_depth = "32"
sc.render.filepath = {full!r}
bpy.ops.render.render(write_still=True)
sc.render.use_border = True
sc.render.use_crop_to_border = True
sc.render.border_min_x, sc.render.border_max_x = 0.3, 0.8
sc.render.border_min_y, sc.render.border_max_y = 0.1, 0.6
sc.render.filepath = {os.path.join(WORK, "crop.exr")!r}
bpy.ops.render.render(write_still=True)
""")
        # 160x120: x 48..128, rows from the bottom 12..72 -> from the top 48..108.
        window = os.path.join(WORK, "window.exr")
        subprocess.run(["oiiotool", full, "--cut", "80x60+48+48", "-o", window], check=True)
        same, log = idiff(window, os.path.join(WORK, "crop.exr"))
        self.assertTrue(same, log)

    def test_percentage_and_transparent_film_hold(self):
        out = os.path.join(WORK, "half.exr")
        python_expr(self.blend, f"""
sc = bpy.context.scene
sc.render.engine = "ZEROSET"
sc.render.resolution_percentage = 50
sc.render.film_transparent = True
sc.render.image_settings.file_format = "OPEN_EXR_MULTILAYER"
sc.render.filepath = {out!r}
bpy.ops.render.render(write_still=True)
""")
        info = subprocess.run(["oiiotool", "--info", out], capture_output=True, text=True).stdout
        self.assertIn("80 x   60", info)
        stats = subprocess.run(["oiiotool", out, "--ch", "ViewLayer.Combined.A", "--printstats"],
                               capture_output=True, text=True).stdout
        self.assertIn("Stats Min: 0.0", stats)  # no object: alpha 0
        self.assertIn("Stats Max: 1.0", stats)

    def test_camera_frames_points_as_blender_projects_them(self):
        p = python_expr(self.blend, """
import random
from bpy_extras.object_utils import world_to_camera_view
from zeroset_blender import convert, gather
sc = bpy.context.scene
cam = sc.camera
rng = random.Random(1)
worst = 0
for case in range(12):
    c = cam.data
    c.type = "ORTHO" if case % 3 == 2 else "PERSP"
    c.sensor_fit = ("AUTO", "HORIZONTAL", "VERTICAL")[case % 3]
    c.lens = rng.uniform(20, 80); c.ortho_scale = rng.uniform(3, 10)
    c.shift_x, c.shift_y = rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)
    sc.render.resolution_x, sc.render.resolution_y = rng.choice([(160, 120), (90, 160), (200, 200)])
    bpy.context.view_layer.update()
    w, h = sc.render.resolution_x, sc.render.resolution_y
    data = gather.gather(bpy.context.evaluated_depsgraph_get(), "/tmp", w, h)
    nc = convert.camera(data["camera"], w, h)
    loc, d, r, u = (nc.get(k) for k in ("location", "direction", "right", "up"))
    for _ in range(50):
        pt = [rng.uniform(-3, 3) for _ in range(3)]
        want = world_to_camera_view(sc, cam, __import__("mathutils").Vector(pt))
        if want.z <= 0:
            continue
        q = convert.to_native_point(pt)
        rel = [q[i] - loc[i] for i in range(3)]
        if nc.get("type") == "orthographic":
            # rel = x0 right + y0 up + t direction
            m = [[r[i], u[i], d[i]] for i in range(3)]
            x0, y0, _ = convert.mat_vec(convert.inverse3(m), rel)
        else:
            m = [[d[i], r[i], u[i]] for i in range(3)]
            t, tx, ty = convert.mat_vec(convert.inverse3(m), rel)
            x0, y0 = tx / t, ty / t
        worst = max(worst, abs(x0 + 0.5 - want.x), abs(y0 + 0.5 - want.y))
print("WORST", worst)
assert worst < 1e-5, worst
""")
        self.assertIn("WORST", p.stdout)

    def test_export_import_export_round_trips(self):
        first = os.path.join(WORK, "rt", "first.yaml")
        os.makedirs(os.path.dirname(first), exist_ok=True)
        self.export_yaml(first)
        second = os.path.join(WORK, "rt", "second.yaml")
        python_expr(None, f"""
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.preferences.addon_enable(module="zeroset_blender")
bpy.ops.import_scene.zeroset(filepath={first!r})
names = sorted(o.name for o in bpy.context.scene.objects)
print("IMPORTED", names)
assert any(o.type == "META" for o in bpy.context.scene.objects), names
assert any(o.type == "MESH" for o in bpy.context.scene.objects), names
cam = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
bpy.context.scene.collection.objects.link(cam)
bpy.context.scene.camera = cam
bpy.context.view_layer.update()
bpy.ops.export_scene.zeroset(filepath={second!r})
""", "--factory-startup")
        a, b = (self.scene_json(p) for p in (first, second))
        blobs = [[o for o in s["objects"] if "blob" in o] for s in (a, b)]
        self.assertEqual(len(blobs[0]), 1)
        self.assertEqual(len(blobs[1]), 1)
        self.assertClose(blobs[0][0]["blob"], blobs[1][0]["blob"])
        self.assertClose(blobs[0][0]["transform"], blobs[1][0]["transform"])
        meshes = [[o for o in s["objects"] if "mesh" in o] for s in (a, b)]
        self.assertEqual(len(meshes[0]), len(meshes[1]))
        self.assertClose(meshes[0][0]["transform"], meshes[1][0]["transform"])

    def test_import_meshes_other_implicit_objects_with_zeroset_mesh(self):
        scene = os.path.join(WORK, "implicit.yaml")
        with open(scene, "w") as f:
            f.write("""zeroset: 1
objects:
  - { name: Ball, sphere: { center: [1, 2, 3], radius: 0.5 } }
  - { name: Ring, torus: { major: 1, minor: 0.25 } }
  - name: PovBlob
    blob: { kernel: pov, components: [{ point: [0, 0, 0], radius: 1, strength: 2 }] }
""")
        p = python_expr(None, f"""
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.preferences.addon_enable(module="zeroset_blender")
bpy.ops.import_scene.zeroset(filepath={scene!r}, resolution=24)
obs = {{o.name: o for o in bpy.context.scene.objects}}
assert sorted(obs) == ["Ball", "PovBlob", "Ring"], sorted(obs)
assert all(o.type == "MESH" and len(o.data.vertices) > 50 for o in obs.values())
# Native (1, 2, 3) is Blender (1, 3, 2); CGAL puts the vertices on the surface.
worst = max(abs(((v.co.x - 1) ** 2 + (v.co.y - 3) ** 2 + (v.co.z - 2) ** 2) ** 0.5 - 0.5)
            for v in obs["Ball"].data.vertices)
print("WORST", worst)
assert worst < 1e-6, worst
""", "--factory-startup")
        self.assertIn("WORST", p.stdout)

    def scene_json(self, yaml_path):
        out = yaml_path + ".json"
        subprocess.run([ZEROSET, "import", yaml_path, "-o", out], check=True)
        with open(out) as f:
            return json.load(f)

    def assertClose(self, x, y, tol=2e-5, where="$"):
        if isinstance(x, dict):
            self.assertEqual(sorted(x), sorted(y), where)
            for k in x:
                self.assertClose(x[k], y[k], tol, f"{where}.{k}")
        elif isinstance(x, list):
            self.assertEqual(len(x), len(y), where)
            for i, (p, q) in enumerate(zip(x, y)):
                self.assertClose(p, q, tol, f"{where}[{i}]")
        elif isinstance(x, float) or isinstance(y, float):
            self.assertAlmostEqual(x, y, delta=tol * max(1.0, abs(x)), msg=where)
        else:
            self.assertEqual(x, y, where)

    def test_frame_range_renders_each_frame_of_an_animation(self):
        blend = os.path.join(WORK, "animated.blend")
        python_expr(self.blend, f"""
ob = bpy.data.objects["Mball"]
ob.location = (0, 0, 0); ob.keyframe_insert("location", frame=1)
ob.location = (0, 0, 1); ob.keyframe_insert("location", frame=2)
bpy.ops.wm.save_as_mainfile(filepath={blend!r})
""")
        out = os.path.join(WORK, "anim_")
        p = blender(blend, "--addons", "zeroset_blender", "-E", "ZEROSET", "-o", out + "####",
                    "-F", "OPEN_EXR_MULTILAYER", "-s", "1", "-e", "2", "-a")
        frames = [out + "0001.exr", out + "0002.exr"]
        for f in frames:
            self.assertTrue(os.path.isfile(f), p.stdout[-2000:])
        same, _ = idiff(*frames)
        self.assertFalse(same, "frames 1 and 2 of a moving metaball are identical")

    def test_failing_zeroset_is_an_error_not_a_black_frame(self):
        fake = os.path.join(WORK, "failing-zeroset")
        with open(fake, "w") as f:
            f.write("#!/bin/sh\necho 'zeroset: error: simulated failure' >&2\nexit 3\n")
        os.chmod(fake, 0o755)
        env = dict(ENV, PATH=os.path.join(WORK, "fakebin") + os.pathsep + "/usr/bin:/bin")
        os.makedirs(os.path.join(WORK, "fakebin"), exist_ok=True)
        shutil.copy(fake, os.path.join(WORK, "fakebin", "zeroset"))
        p, exr = self.render_cli("failing")
        self.assertTrue(os.path.isfile(exr))  # the real one works
        os.remove(exr)
        out = os.path.join(WORK, "failing_")
        p = blender(self.blend, "--addons", "zeroset_blender", "-E", "ZEROSET", "-o",
                    out + "####", "-F", "PNG", "-f", "1", env=env, check=False)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("simulated failure", p.stdout + p.stderr)
        self.assertFalse(os.path.exists(out + "0001.png"))
        env = dict(ENV, PATH="/usr/bin:/bin")
        p = blender(self.blend, "--addons", "zeroset_blender", "-E", "ZEROSET", "-o",
                    out + "####", "-F", "PNG", "-f", "1", env=env, check=False)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("no 'zeroset' executable on PATH", p.stdout + p.stderr)
        self.assertFalse(os.path.exists(out + "0001.png"))

    def test_unsupported_objects_are_left_out_with_one_warning_each(self):
        blend = os.path.join(WORK, "unsupported.blend")
        python_expr(self.blend, f"""
bpy.ops.object.text_add(location=(0, 0, 2))
bpy.context.active_object.name = "Caption"
bpy.ops.curve.primitive_bezier_circle_add(location=(0, 0, -2))
bpy.context.active_object.data.bevel_depth = 0.1
bpy.context.active_object.name = "Ring"
bpy.ops.wm.save_as_mainfile(filepath={blend!r})
""")
        p, exr = self.render_cli("unsupported", blend=blend)
        self.assertEqual(p.returncode, 0, p.stdout[-2000:])
        self.assertTrue(os.path.isfile(exr))
        self.assertEqual(p.stdout.count("font 'Caption': text objects are not modelled"), 1, p.stdout)
        self.assertEqual(p.stdout.count("curve 'Ring': curve objects are not modelled"), 1, p.stdout)

    def test_pov_export_of_blender_metaballs_passes_compare(self):
        pov = os.path.join(WORK, "pov", "scene.pov")
        os.makedirs(os.path.dirname(pov), exist_ok=True)
        python_expr(self.blend, f"""
for ob in list(bpy.context.scene.objects):
    if ob.type == "MESH":
        bpy.data.objects.remove(ob)
bpy.context.view_layer.update()
bpy.ops.export_scene.zeroset_pov(filepath={pov!r})
""")
        with open(pov) as f:
            text = f.read()
        self.assertIn("isosurface", text)
        self.assertIn("max_gradient", text)
        p = subprocess.run([ZEROSET, "compare", pov, "--width", "80", "--height", "60"],
                           capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stdout[-3000:] + p.stderr[-2000:])


if __name__ == "__main__":
    if BLENDER is None:
        print("blender is not installed: skipped")
        sys.exit(77)
    unittest.main(argv=sys.argv[:1] + sys.argv[4:], verbosity=2)  # then optional test names
