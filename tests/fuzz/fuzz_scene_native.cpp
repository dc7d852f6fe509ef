// libFuzzer target: the native YAML/JSON scene importer, then the scene build and a few pixels.
// Property: any text either loads or throws SceneError (a located message); an accepted scene
// builds and renders without a crash, a sanitizer report or a NaN colour.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "core/render/render.h"
#include "importers/native/native_importer.h"

using namespace zs;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    if (size > 64 * 1024) return -1;  // big inputs only slow the search down
    std::string_view text(reinterpret_cast<const char *>(data), size);
    // Work in proportion to a number in the text (a blob's `generate: { count }`, slow under ASan:
    // docs/bench.md, "Measurements cited by the code") is bounded as a user bounds it, with a
    // limit: the importer refuses before it makes anything (regression:
    // tests/fuzz/regressions/fuzz_scene_native/generate-count-over-the-limit-*).
    Limits limits;
    limits.blobComponents = 5000;
    SceneDesc scene;
    try {
        scene = ParseNativeScene(text, "fuzz.yaml", limits);
    } catch (const SceneError &) {
        return 0;
    }
    // Accepted: build it and trace three pixels of a tiny image (the fuzzer's time goes into the
    // importer and the build, not into rendering).
    try {
        RenderScene rs(scene, "", 8, 6);
        RenderOptions opt;
        opt.width = 8;
        opt.height = 6;
        opt.threads = 1;
        opt.maxDepth = 2;
        for (int i = 0; i < 3; ++i) {
            RGB c = rs.RenderPixel((i * 3) % 8, (i * 2) % 6, opt);
            if (std::isnan(c.r) || std::isnan(c.g) || std::isnan(c.b)) {
                std::fprintf(stderr, "NaN colour at pixel %d\n", i);
                std::abort();
            }
        }
    } catch (const SceneError &) {
        // Build-time refusals (e.g. a mesh file that is missing) are located errors too.
    }
    return 0;
}
