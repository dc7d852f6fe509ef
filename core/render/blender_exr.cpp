#include "core/render/blender_exr.h"

#include <algorithm>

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

std::string ReadBlenderExr(const std::string &path, BlenderPasses *passes,
                           const std::string &viewLayer) {
    Image all;
    std::vector<std::string> names;
    std::string err;
    if (!ReadImageChannels(path, &all, &names, &err)) return "cannot read '" + path + "': " + err;
    std::string layer = viewLayer;
    if (layer.empty()) {
        const std::string alpha = ".Combined.A";
        for (const std::string &n : names)
            if (n.size() > alpha.size() &&
                n.compare(n.size() - alpha.size(), alpha.size(), alpha) == 0) {
                layer = n.substr(0, n.size() - alpha.size());
                break;
            }
        if (layer.empty()) return "'" + path + "' has no <layer>.Combined.A channel";
    }
    auto index = [&](const std::string &pass) {
        auto it = std::find(names.begin(), names.end(), layer + "." + pass);
        return it == names.end() ? -1 : int(it - names.begin());
    };
    // Copies the named channels into one image; false if any is missing.
    auto take = [&](std::initializer_list<const char *> channels, Image *out) {
        std::vector<int> idx;
        for (const char *c : channels) {
            idx.push_back(index(c));
            if (idx.back() < 0) return false;
        }
        *out = Image(all.width, all.height, int(idx.size()));
        for (size_t p = 0; p < size_t(all.width) * all.height; ++p)
            for (size_t k = 0; k < idx.size(); ++k)
                out->pixels[p * idx.size() + k] = all.pixels[p * all.channels + idx[k]];
        return true;
    };
    if (!take({"Combined.R", "Combined.G", "Combined.B", "Combined.A"}, &passes->combined))
        return "'" + path + "' lacks the Combined RGBA channels of layer '" + layer + "'";
    if (!take({"Depth.Z"}, &passes->depth))
        return "'" + path + "' lacks the Depth.Z channel of layer '" + layer + "'";
    if (!take({"Normal.X", "Normal.Y", "Normal.Z"}, &passes->normal)) passes->normal = Image();
    return "";
}

}  // namespace zs
