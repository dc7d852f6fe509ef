#include "core/render/blender_exr.h"

#include "core/render/image_io.h"

namespace zs {

BlenderPasses MakeBlenderPasses(const RenderResult &r) {
    const Image &beauty = r.beauty;
    const int w = beauty.width, h = beauty.height;
    const bool geometry = r.mask.width == w && r.mask.height == h;
    BlenderPasses p{Image(w, h, 4), Image(w, h, 1), Image(w, h, 3)};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float *b = beauty.At(x, y);
            float *c = p.combined.At(x, y);
            c[0] = b[0];
            c[1] = b[1];
            c[2] = b[2];
            c[3] = beauty.channels == 4 ? b[3] : 1.f;
            bool hit = geometry && r.mask.At(x, y)[0] > 0;
            p.depth.At(x, y)[0] = hit ? r.cameraDepth.At(x, y)[0] : kBlenderNoHitDepth;
            if (hit) {
                const float *n = r.normal.At(x, y);
                float *bn = p.normal.At(x, y);
                bn[0] = n[0];
                bn[1] = n[2];
                bn[2] = n[1];
            }
        }
    return p;
}

std::string WriteBlenderExr(const std::string &path, const BlenderPasses &p,
                            const std::string &viewLayer) {
    // Dots are fine ("ViewLayer.001"): Blender takes the last two tokens as pass and channel and
    // everything before them as the layer.
    if (viewLayer.empty()) return "the view layer name is empty";
    const std::string pre = viewLayer + ".";
    return WriteLayeredExr(path, {{pre + "Combined.R", &p.combined, 0},
                                  {pre + "Combined.G", &p.combined, 1},
                                  {pre + "Combined.B", &p.combined, 2},
                                  {pre + "Combined.A", &p.combined, 3},
                                  {pre + "Depth.Z", &p.depth, 0},
                                  {pre + "Normal.X", &p.normal, 0},
                                  {pre + "Normal.Y", &p.normal, 1},
                                  {pre + "Normal.Z", &p.normal, 2}});
}

}  // namespace zs
