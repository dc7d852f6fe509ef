#include "core/render/render.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <new>
#include <thread>
#include <type_traits>

#include "core/math/hash.h"
#include "core/math/srgb.h"
#include "core/mutation.h"
#include "core/render/antialias.h"
#include "core/render/interrupt.h"
#include "core/render/noise.h"
#include "core/render/pattern.h"
#include "core/shapes/csg.h"

namespace zs {

namespace {

constexpr int kTileSize = 16;
// How far a ray that hits nothing travels through fog (POV-Ray's BOUND_HUGE).
constexpr double kMissDepth = 2e10;
// POV-Ray skips lights at grazing incidence: cos < EPSILON (1e-10) contributes nothing.
constexpr double kPovEpsilon = 1e-10;

// Where secondary rays start: the hit moved off the surface, to the side `towards` points to, by
// its error bound (pbrt's OffsetRayOrigin idea, with the shape's own bound).
inline Point3 OffsetOrigin(const SurfaceInteraction &si, const Vec3 &towards) {
    Normal3 n = FaceForward(si.n, towards);
    return si.p + n * (2 * si.pError);
}

// POV-Ray's fading of light travelling `depth` inside an interior: towards fade_color as
// 1 / (1 + (depth / fade_distance)^fade_power), or exponentially for fade_power >= 1000.
RGB Fade(const Material &m, double depth) {
    const RGB one{1, 1, 1};
    const double x = depth / m.fadeDistance;
    if (m.fadePower >= 1000) {
        const RGB k = (one - m.fadeColor) * (-x);
        return {std::exp(k.r), std::exp(k.g), std::exp(k.b)};
    }
    const double att = 1 + std::pow(x, m.fadePower);
    return m.fadeColor + (one - m.fadeColor) * (1 / att);
}

// The way from a point to a light: the unit direction the light comes from, how far the shadow
// ray goes, and the light's attenuation there (POV-Ray's ComputeOneWhiteLightRay and
// Attenuate_Light: parallel and cylinder lights shine along their axis, spotlights and cylinders
// fade towards their falloff, fade_distance/fade_power with distance).
struct LightRay {
    Vec3 direction;
    double distance = 0, attenuation = 1;
};

// POV-Ray's ComputeReflectivity: the reflection's colour at cos(incidence) cosI, blended from
// min (facing) to max (grazing) by (1 - cosI)^falloff or by Fresnel's formula (unpolarised) for
// the ior ratio (used only with fresnel); scales the reflected ray's weight.
RGB Reflectivity(const Material &m, double cosI, double ior, double &weight) {
    const RGB &lo = m.reflectionMin, &hi = m.reflectionMax;
    if (!m.fresnel && lo == hi) {  // reflection x: the same at every angle
        weight *= hi.Max();
        return hi;
    }
    if (!m.fresnel) {
        weight *= std::max(hi.Max(), lo.Max());
        const double f = std::abs(m.reflectionFalloff - 1) > kPovEpsilon
                             ? std::pow(1 - cosI, m.reflectionFalloff)
                             : 1 - cosI;
        if (std::abs(f) < kPovEpsilon) return lo;
        if (std::abs(f - 1) < kPovEpsilon) return hi;
        return hi * f + lo * (1 - f);
    }
    RGB r = hi;
    if (const double sq = ior * ior + cosI * cosI - 1; sq > 0) {
        const double g = std::sqrt(sq);
        auto sqr = [](double v) { return v * v; };
        double f = 0.5 * sqr(g - cosI) / sqr(g + cosI);
        f *= 1 + sqr(cosI * (g + cosI) - 1) / sqr(cosI * (g - cosI) + 1);
        f = std::clamp(f, 0.0, 1.0);
        r = hi * f + lo * (1 - f);
    }
    weight *= r.Max();
    return r;
}

// metallic: highlights (and metallic reflections) tinted by the surface colour, less so towards
// grazing incidence (POV-Ray's empirical Fresnel curve of the angle whose cosine is cosA).
RGB MetallicTint(double metallic, double cosA, const RGB &color) {
    const double x = std::abs(std::acos(std::clamp(cosA, -1.0, 1.0))) / (kPi / 2);
    const double f = std::clamp(0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903, 0.0, 1.0);
    const double k = metallic * (1 - f);
    return {1 + k * (color.r - 1), 1 + k * (color.g - 1), 1 + k * (color.b - 1)};
}

// crand's grain: a number in [0, 1) fixed by the point and the light (the same image on any
// thread count and every run; POV-Ray draws from a random sequence instead).
// The deterministic "random" numbers (area-light jitter, crand): bits fixed by a point, and
// MurmurHash3's finaliser rounds to spread a salt over them.
uint64_t PointBits(const Point3 &p) {
    return std::hash<double>{}(p.x) ^ (std::hash<double>{}(p.y) << 1) ^
           (std::hash<double>{}(p.z) << 2);
}

double Grain(const Point3 &p, size_t light) {
    const uint64_t h = MixBits(PointBits(p) ^ (uint64_t(light) * 0x9E3779B97F4A7C15ull));
    return double(h >> 11) * 0x1.0p-53;
}

// A texture's shaded value (or shadow filter), f(plain texture, point), through its patterned
// textures: a discrete pattern's cell picks one, a continuous pattern's value blends the two
// entries of the map around it linearly, `average` weighs every texture by its value (POV-Ray's
// ComputeOneTextureColour). The textures under a pattern are evaluated at the point its
// turbulence moved (`at` is in render space throughout).
template <class F>
RGB Textured(const Material &t, const Point3 &at, F &&f) {
    if (!t.textureMap) return f(t, at);
    const TextureMapDesc &map = *t.textureMap;
    const size_t n = map.textures.size();
    if (n == 0) return {};
    const Point3 warped = WarpedPoint(map.pattern, t.patternFromRender.ApplyPoint(at));
    const Point3 next = t.patternFromRender.ApplyInversePoint(warped);
    if (map.average) {
        RGB sum;
        double total = 0;
        for (size_t i = 0; i < n; ++i) {
            sum += Textured(map.textures[i], next, f) * map.values[i];
            total += map.values[i];
        }
        return total != 0 ? sum * (1 / total) : RGB{};
    }
    if (map.pattern.kind == PatternDesc::Kind::ImageMap) {  // a material map
        if (!map.pattern.image) return Textured(map.textures[0], next, f);
        size_t number = size_t(std::max(0, ImageMaterialNumber(*map.pattern.image, warped)));
        if (number > n) number %= n;  // POV-Ray's rule: above the count, modulo it
        return Textured(map.textures[std::min(number, n - 1)], next, f);
    }
    const double v = PatternValueWarped(map.pattern, warped);
    if (map.pattern.Discrete()) {
        // The cell index, kept inside the list (a NaN picks the first).
        const size_t cell = v >= 1 ? std::min(size_t(std::min(v, double(n))), n - 1) : 0;
        return Textured(map.textures[cell], next, f);
    }
    // POV-Ray's Search_Blend_Map: below the first entry the first, from the last the last.
    size_t cur = 0;
    while (cur < n && !(v < map.values[cur])) ++cur;
    if (cur == 0) return Textured(map.textures[0], next, f);
    if (cur == n) return Textured(map.textures[n - 1], next, f);
    const double w = (v - map.values[cur - 1]) / (map.values[cur] - map.values[cur - 1]);
    return Textured(map.textures[cur], next, f) * w +
           Textured(map.textures[cur - 1], next, f) * (1 - w);
}

// A material's pigment at the shaded point `at` of the surface si: with uv_mapping, at the
// surface's texture coordinates (u, v, 0) where it has them.
inline ColorFT SurfaceColor(const Material &m, const Point3 &at, const SurfaceInteraction &si) {
    if (m.pigment && m.pigment->uvMapping && si.hasUv)
        return PigmentColor(*m.pigment,
                            m.pigment->objectFromPattern.ApplyInversePoint(Point3(si.u, si.v, 0)));
    return MaterialColor(m, at);
}

double CubicStep(double low, double high, double x) {
    if (x < low) return 0;
    if (x >= high) return 1;
    const double t = (x - low) / (high - low);
    return (3 - 2 * t) * t * t;
}

// TowardsLight for lights with an axis or an attenuation.
LightRay TowardsShapedLight(const LightDesc &light, const Point3 &p) {
    using Type = LightDesc::Type;
    LightRay r;
    const Vec3 toCenter = light.position - p;
    const Vec3 axis = Normalize(light.pointAt - light.position);  // where it shines
    if (light.type == Type::Cylinder) {
        const Vec3 back = light.position - light.pointAt;
        r.direction = Normalize(back);
        r.distance = Dot(toCenter, back) / Length(back);
    } else {
        r.distance = Length(toCenter);
        if (!(r.distance > 0)) return r;
        r.direction = toCenter / r.distance;
        if (light.parallel) {
            r.distance *= -Dot(axis, r.direction);
            r.direction = -axis;
        }
    }
    if (light.type == Type::Spot) {
        const double cosTheta = -Dot(r.direction, axis);
        if (!(cosTheta > 0)) return r.attenuation = 0, r;
        r.attenuation = std::pow(cosTheta, light.tightness);
        const double radius = std::cos(light.radius * M_PI / 180);
        const double falloff = std::cos(light.falloff * M_PI / 180);
        if (radius > 0 && cosTheta < radius) r.attenuation *= CubicStep(falloff, radius, cosTheta);
    } else if (light.type == Type::Cylinder) {
        const Vec3 v = p - light.position;
        const double k = Dot(v, axis);
        if (!(k > 0)) return r.attenuation = 0, r;
        const double len = Length(v - axis * k);
        if (!(len < light.falloff)) return r.attenuation = 0, r;
        const double d = 1 - len / light.falloff;
        r.attenuation = std::pow(d, light.tightness);
        if (light.radius > 0 && len > light.radius)
            r.attenuation *= CubicStep(0, 1 - light.radius / light.falloff, d);
    }
    if (r.attenuation > 0 && light.fadePower > 0 && std::abs(light.fadeDistance) > kPovEpsilon)
        r.attenuation *= 2 / (1 + std::pow(r.distance / light.fadeDistance, light.fadePower));
    return r;
}

inline LightRay TowardsLight(const LightDesc &light, const Point3 &p) {
    if (light.type != LightDesc::Type::Point || light.parallel || light.fadePower != 0)
        return TowardsShapedLight(light, p);
    // The common case, on every hit: no axis, no attenuation.
    LightRay r;
    const Vec3 toCenter = light.position - p;
    r.distance = Length(toCenter);
    if (r.distance > 0) r.direction = toCenter / r.distance;
    return r;
}

// Bar: redrawn when the percentage changes, only on a terminal. Lines: "progress DONE TOTAL" for
// every finished tile, counted under the lock so the numbers a parent reads never go backwards.
class Progress {
  public:
    Progress(ProgressStyle style, int total)
        : style_(style == ProgressStyle::Bar && !isatty(2) ? ProgressStyle::None : style),
          total_(total) {
        if (style_ == ProgressStyle::Lines) Print(0);
    }
    void TileDone() {
        if (style_ == ProgressStyle::None) return;
        std::lock_guard<std::mutex> lock(mutex_);
        Print(++done_);
    }

  private:
    void Print(int done) {
        if (style_ == ProgressStyle::Lines) {
            std::fprintf(stderr, "progress %d %d\n", done, total_);
            std::fflush(stderr);
            return;
        }
        int percent = total_ ? done * 100 / total_ : 100;
        if (percent == lastPercent_) return;
        lastPercent_ = percent;
        int bars = percent / 2;
        std::fprintf(stderr, "\rrendering [%-50.*s] %3d%%", bars,
                     "##################################################", percent);
        if (done == total_) std::fprintf(stderr, "\n");
        std::fflush(stderr);
    }

    ProgressStyle style_;
    int total_, done_ = 0, lastPercent_ = -1;
    std::mutex mutex_;
};

// A union's nearest hit is its nearest child's, and it occludes where a child does, so the scene's
// BVH may hold the children of top-level unions instead of the union (POV-Ray splits unions into
// its bounding tree the same way): a union of 24 tori is then 24 leaves, not one leaf that tests
// every torus on every ray.
// Each element keeps the flags of the object it was built from and of the unions around it.
void AddSplittingUnions(const Shape *s, const ObjectDesc &obj, uint8_t inherited,
                        std::vector<const Shape *> &out, std::vector<uint8_t> &masks) {
    const uint8_t mask = inherited | (obj.noImage ? kNoImage : 0) |
                         (obj.noReflection ? kNoReflection : 0) | (obj.noShadow ? kNoShadow : 0);
    const auto *csg = dynamic_cast<const Csg *>(s);
    const auto *desc = std::get_if<CsgDesc>(&obj.shape);
    if (csg && csg->GetOp() == Csg::Op::Union && desc &&
        desc->children.size() == csg->Children().size()) {
        for (size_t i = 0; i < desc->children.size(); ++i)
            AddSplittingUnions(csg->Children()[i].get(), desc->children[i], mask, out, masks);
        return;
    }
    out.push_back(s);
    masks.push_back(mask);
}

}  // namespace

std::string ValidateCrop(const PixelWindow &c, int width, int height) {
    char buf[200];
    if (c.x0 < 0 || c.y0 < 0 || c.x1 > width || c.y1 > height) {
        std::snprintf(buf, sizeof(buf),
                      "crop window %d,%d,%d,%d is not inside the %dx%d image (expected 0 <= X0 < "
                      "X1 <= %d, 0 <= Y0 < Y1 <= %d)",
                      c.x0, c.y0, c.x1, c.y1, width, height, width, height);
        return buf;
    }
    if (c.x1 <= c.x0 || c.y1 <= c.y0) {
        std::snprintf(buf, sizeof(buf),
                      "crop window %d,%d,%d,%d is empty (expected X0 < X1 and Y0 < Y1; X1, Y1 "
                      "exclusive)",
                      c.x0, c.y0, c.x1, c.y1);
        return buf;
    }
    return "";
}

RenderScene::RenderScene(const SceneDesc &scene, const std::string &runSolver, int width,
                         int height)
    : objects_(BuildObjects(scene, runSolver)),
      camera_(scene.camera, width, height),
      lights_(scene.lights),
      background_(scene.background),
      ambientLight_(scene.ambientLight),
      legacyOpacity_(scene.settings.legacyOpacity),
      workingGamma_(scene.settings.workingGamma),
      gammaOff_(scene.settings.gammaOff),
      sky_(scene.skySphere),
      fogs_(scene.fogs),
      noiseGenerator_(scene.noiseGenerator),
      iridWavelength_(scene.settings.iridWavelength),
      adcBailout_(scene.settings.adcBailout) {
    for (const Material &m : objects_.materials) anyTransparent_ |= m.Transparent();
    for (const RainbowDesc &d : scene.rainbows) {  // POV-Ray's Parse_Rainbow's frame
        Rainbow rb;
        rb.desc = d;
        rb.antisolar = Normalize(d.direction);
        const Vec3 up = Normalize(d.up);
        rb.right = Normalize(Cross(up, rb.antisolar));
        rb.up = Normalize(Cross(rb.antisolar, rb.right));
        rb.start = (d.angle - 0.5 * d.width) * (M_PI / 180);
        rb.width = d.width * (M_PI / 180);
        rb.arc = d.arcAngle * (M_PI / 360);
        rb.falloff = d.falloffAngle * (M_PI / 360);
        rb.falloffWidth = rb.arc - rb.falloff;
        rainbows_.push_back(rb);
    }
    atmosphere_ = !fogs_.empty() || !rainbows_.empty();
    for (size_t i = 0; i < objects_.shapes.size(); ++i)
        AddSplittingUnions(objects_.shapes[i].get(), scene.objects[i], 0, elements_, masks_);
    aggregate_ = Aggregate(elements_, masks_);
}

bool RenderScene::SurfaceBetween(const Point3 &a, const Point3 &b) const {
    // Per element, not for the scene as a whole: from inside one object of a split union, the
    // surface of another one is still a crossing.
    for (const Shape *s : elements_)
        if (s->Inside(a) != s->Inside(b)) return true;
    return false;
}

int RenderScene::SurfacesBetween(const Point3 &a, const Point3 &b) const {
    int n = 0;
    for (const Shape *s : elements_) n += s->Inside(a) != s->Inside(b);
    return n;
}

int RenderScene::NormalOrientation(const Ray &r) const {
    const std::optional<ShapeHit> hit = aggregate_.Intersect(r, 0, kInf);
    if (!hit || !hit->leaf->NormalFollowsInside()) return 0;
    const SurfaceInteraction si = hit->leaf->Surface(r, hit->t);
    if (!IsFinite(si.p) || !IsFinite(si.n) || !(Length(si.n) > 0)) return 0;
    const Vec3 n = Normalize(si.n);
    // +1: inside at p - h n and outside at p + h n; -1 the other way; 0 if the primitive's surface
    // does not cross the segment (a wall thinner than h, no inside at all).
    auto side = [&](double h) {
        const bool below = hit->leaf->Inside(si.p - h * n), above = hit->leaf->Inside(si.p + h * n);
        return below == above ? 0 : below ? 1 : -1;
    };
    const double far = std::max(1e-5 * Distance(si.p, r.o), 16 * si.pError);
    const double near = std::max(far / 8, 2 * si.pError);
    const int a = side(far), b = side(near);
    return a == b ? a : 0;
}

std::optional<SurfaceInteraction> RenderScene::FirstHit(const Ray &r) const {
    return Trace(r, ThreadStats(), kNoImage);
}

RGB RenderScene::Shadowed(const SurfaceInteraction &si, const Point3 &target, RGB color, int li,
                          bool cache, const PathState &path, TraceContext &ctx) const {
    ++ctx.stats.shadowRays;
    const Point3 o = OffsetOrigin(si, target - si.p);
    if (anyTransparent_) return ShadowedThrough(o, target, color, path);
    const Shape **cached = cache ? ctx.LastOccluder(path.depth, li) : nullptr;
    const Ray shadow{o, target - o};
    if (cached && *cached && (*cached)->Occluded(shadow, 0, 1)) return {};
    if (cached) *cached = nullptr;  // a lit point: the next one is likely lit too
    if (aggregate_.Occluded(shadow, 0, 1, cached, kNoShadow)) return {};
    return color;
}

RGB RenderScene::ShadowedThrough(Point3 o, const Point3 &target, RGB color,
                                 const PathState &path) const {
    // Through transparent objects: every surface the segment crosses filters the light by what
    // its pigment transmits there (and by the fade of the interior it leaves: the shadow ray
    // starts in the interiors of the ray that found the point, and enters and leaves objects at
    // their surfaces), until an opaque one stops it. No refraction: POV-Ray's filtered shadows,
    // with its fake caustics.
    Interiors inside = path.interiors;
    for (int crossings = 0; crossings < 64; ++crossings) {
        const Ray shadow{o, target - o};
        const std::optional<ShapeHit> hit = aggregate_.Intersect(shadow, 0, 1, kNoShadow);
        if (!hit) return color;
        const SurfaceInteraction at = hit->leaf->Surface(shadow, hit->t);
        if (!IsFinite(at.p) || !IsFinite(at.n)) return color;
        static const Material kDefault;
        const Material &m = at.material ? *at.material : kDefault;
        // The interior_texture where the shadow ray leaves through the surface.
        const Material &tex = m.inside && Dot(at.n, shadow.d) > 0 ? *m.inside : m;
        // What a plain texture lets through at q (POV-Ray's ComputeShadowTexture).
        auto filter = [&](const Material &t, const Point3 &q) {
            RGB through = SurfaceColor(t, q, at).Transmitted();
            for (const Material &layer : t.under)
                if (!through.IsBlack()) through *= SurfaceColor(layer, q, at).Transmitted();
            if (m.caustics != 0 && !through.IsBlack()) {
                // POV-Ray's fake caustics: each layer brightens the light by 1 + |cos|^(45 c).
                const Vec3 d = Normalize(shadow.d);
                for (size_t i = 0; i <= t.under.size(); ++i) {
                    const Material &layer = i == 0 ? t : t.under[i - 1];
                    const Normal3 n =
                        layer.normal
                            ? PerturbedNormal(*layer.normal, layer.normalFromRender, q, at.n)
                            : at.n;
                    through = through * (1 + std::pow(std::abs(Dot(n, d)), 45 * m.caustics));
                }
            }
            return through;
        };
        RGB through;
        std::vector<WeightedTexture> blended;
        if (m.blend) m.blend->At(at.p, blended);
        for (const WeightedTexture &w : blended)
            if (w.weight >= adcBailout_) through += Textured(*w.texture, at.p, filter) * w.weight;
        if (blended.empty()) through = Textured(tex, at.p, filter);
        if (through.IsBlack()) return {};
        color *= through;
        if (m.fadeDistance != 0 && m.fadePower > 0 && inside.Contains(&m))
            color *= Fade(m, Distance(at.p, o));
        // The shadow ray enters or leaves the object here (POV-Ray's ComputeShadowMedia).
        if (!inside.Remove(&m)) inside.Push(&m);
        if (color.Max() < 1e-10) return {};
        o = OffsetOrigin(at, shadow.d);
    }
    return {};
}

RGB RenderScene::AreaShadowed(const SurfaceInteraction &si, const LightDesc &light, RGB color,
                              const PathState &path, TraceContext &ctx) const {
    const int n1 = light.size1, n2 = light.size2;
    Vec3 axis1 = light.axis1, axis2 = light.axis2;
    if (light.orient) {
        // Turned to face the point, square, with axis1's length.
        const Vec3 d = Normalize(light.position - si.p);
        const Vec3 up = std::abs(std::abs(d.z) - 1) < 0.01 ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
        const double len = Length(axis1);
        axis1 = Normalize(Cross(d, up));
        axis2 = Normalize(Cross(d, axis1)) * len;
        axis1 = axis1 * len;
    }
    // The grid point's shadow, once each (corners are shared by neighbouring cells).
    thread_local std::vector<RGB> grid;
    thread_local std::vector<char> known;
    grid.assign(size_t(n1 * n2), RGB{});
    known.assign(size_t(n1 * n2), 0);
    // Jitter: a deterministic offset per grid point and hit point (the same image on any
    // thread count and every run; not POV-Ray's random sequence).
    auto jitter = [&](int u, int v, int axis) {
        const uint64_t h =
            MixRounds(PointBits(si.p) ^ (uint64_t(u) * 0x9E3779B97F4A7C15ull) ^
                      (uint64_t(v) * 0xC2B2AE3D27D4EB4Full) ^ (uint64_t(axis) << 61));
        return double(h >> 11) * 0x1.0p-53 - 0.5;
    };
    auto sample = [&](int u, int v) -> RGB {
        const size_t k = size_t(u * n2 + v);
        if (known[k]) return grid[k];
        double ju = u, jv = v;
        if (light.jitter) ju += jitter(u, v, 0), jv += jitter(u, v, 1);
        Vec3 offset;
        if (light.circular) {
            ju = ju / (n1 - 1) - 0.5 + 0.001;
            jv = jv / (n2 - 1) - 0.5 + 0.001;
            const double scale =
                std::max(std::abs(ju), std::abs(jv)) / std::sqrt(ju * ju + jv * jv);
            offset = axis1 * (ju * scale) + axis2 * (jv * scale);
        } else {
            if (n1 > 1) offset += axis1 * (ju / (n1 - 1) - 0.5);
            if (n2 > 1) offset += axis2 * (jv / (n2 - 1) - 0.5);
        }
        known[k] = 1;
        return grid[k] = Shadowed(si, light.position + offset, color, 0, false, path, ctx);
    };
    auto distance = [](const RGB &a, const RGB &b) {
        return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
    };
    // POV-Ray's recursion over the cell [u1, u2] x [v1, v2], without a stack of its own: the
    // depth is at most log2 of the grid size.
    auto cell = [&](auto &self, int u1, int v1, int u2, int v2, int level) -> RGB {
        const RGB c[4] = {sample(u1, v1), sample(u2, v1), sample(u1, v2), sample(u2, v2)};
        if ((u2 - u1 > 1 || v2 - v1 > 1) &&
            (level < light.adaptive || distance(c[0], c[1]) > 0.1 || distance(c[1], c[3]) > 0.1 ||
             distance(c[3], c[2]) > 0.1 || distance(c[2], c[0]) > 0.1)) {
            const int ul = int(std::floor((u1 + u2) / 2.0)), uh = int(std::ceil((u1 + u2) / 2.0));
            const int vl = int(std::floor((v1 + v2) / 2.0)), vh = int(std::ceil((v1 + v2) / 2.0));
            const RGB s =
                self(self, u1, v1, ul, vl, level + 1) + self(self, uh, v1, u2, vl, level + 1) +
                self(self, u1, vh, ul, v2, level + 1) + self(self, uh, vh, u2, v2, level + 1);
            return s * 0.25;
        }
        return (c[0] + c[1] + c[2] + c[3]) * 0.25;
    };
    return cell(cell, 0, 0, n1 - 1, n2 - 1, 0);
}

RGB RenderScene::Transmit(const Ray &r, const SurfaceInteraction &si, const Normal3 &n,
                          double weight, const PathState &path, TraceContext &ctx,
                          bool &tir) const {
    const Material *m = si.material;
    PathState next = path;
    next.weight = weight;
    // The ratio of iors across the surface, from the interiors the ray is in (POV-Ray's rule:
    // nested objects count as outside their container, overlaps as the one entered last).
    Interiors &in = next.interiors;
    double ior;
    if (in.n == 0) {
        in.Push(m);
        ior = 1 / m->ior;
    } else if (in.Innermost() == m) {
        in.Remove(m);
        ior = m->ior / (in.n ? in.Innermost()->ior : 1.0);
    } else if (in.Remove(m)) {
        ior = 1;
    } else {
        ior = in.Innermost()->ior / m->ior;
        in.Push(m);
    }
    const Vec3 d = Normalize(r.d);
    if (std::abs(ior - 1) < kPovEpsilon) {
        // The same medium on both sides: the ray goes on, not counted as a new ray on the path.
        return Li({OffsetOrigin(si, d), d}, next, ctx);
    }
    // n faces the incoming ray; Heckbert's refraction.
    const double cosI = -Dot(d, n);
    const double k = 1 + ior * ior * (cosI * cosI - 1);
    next.depth = path.depth + 1;
    if (k < 0) {
        tir = true;
        next.interiors = path.interiors;
        next.reflected = true;
        const Vec3 refl = d + n * (2 * cosI);
        ++ctx.stats.reflectionRays;
        const RGB seen = Li({OffsetOrigin(si, refl), refl}, next, ctx);
        // A reflection, irid's film tints it (POV-Ray's ComputeReflection).
        return m->irid > 0 ? seen * Iridescence(*m, Normalize(refl), d, n, si.p) : seen;
    }
    const Vec3 t = d * ior + n * (ior * cosI - std::sqrt(k));
    ++ctx.stats.transmittedRays;
    return Li({OffsetOrigin(si, t), t}, next, ctx);
}

RGB RenderScene::Iridescence(const Material &m, const Vec3 &l, const Vec3 &eye, const Normal3 &n,
                             const Point3 &p) const {
    double thickness = m.iridThickness;
    if (m.iridTurbulence != 0) {
        // POV-Ray's fixed turbulence for the film: 5 octaves, omega 0.5, lambda 2.
        const double t = Turbulence(p, {5, 0.5f, 2.0f}, noiseGenerator_);
        thickness *= 1 + (2 * t - 1) * m.iridTurbulence;
    }
    const double phase = 2 * kPi * thickness * (std::abs(Dot(n, l)) + std::abs(Dot(n, eye)));
    const RGB &w = iridWavelength_;
    return {1 + m.irid * std::cos(phase / w.r), 1 + m.irid * std::cos(phase / w.g),
            1 + m.irid * std::cos(phase / w.b)};
}

RGB RenderScene::LayerLight(const ShadeLayer &s, const LightDesc &light, const RGB &lightColor,
                            const Vec3 &l, const Vec3 &eye, const Point3 &p, size_t li,
                            bool twoSided) const {
    const Material &m = *s.m;
    const double cosL = Dot(s.n, l);
    // Light from behind: a backside diffuse's, or (double_illuminate) lit as from the
    // front, by |cos| (POV-Ray's ComputeOneDiffuseLight).
    const bool back = cosL < kPovEpsilon && !twoSided;
    RGB lit;
    if (const double diffuse = back ? m.diffuseBack : m.diffuse; diffuse > 0) {
        const double a = std::abs(cosL);
        double intensity =
            (m.brilliance != 1 ? std::pow(a, m.brilliance) : a) * diffuse * s.opacity;
        if (m.crand > 0) intensity -= Grain(p, li) * m.crand;
        lit = s.pigment.rgb * lightColor * intensity;
    }
    // A shadowless light (POV-Ray's fill light) makes no highlights, nor does light
    // from behind.
    if (!light.shadowless && !back) {
        RGB highlight = m.metallic > 0 ? lightColor * MetallicTint(m.metallic, cosL, s.pigment.rgb)
                                       : lightColor;
        if (ZS_MUTANT("highlight")) highlight = highlight * (1 + ZS_MUTANT_AMOUNT());
        if (m.phong > 0) {
            const Vec3 reflected = eye - s.n * (2 * Dot(eye, s.n));
            const double cosR = Dot(reflected, l);
            if (cosR > 0 && (m.phongSize < 60 || cosR > 0.0008))
                lit += highlight * (m.phong * std::pow(cosR, m.phongSize));
        }
        if (m.specular > 0) {
            const Vec3 halfway = (l - eye) * 0.5;
            if (const double len = Length(halfway); len > 0) {
                const double cosH = Dot(halfway, s.n) / len;
                // POV-Ray stores 1 / roughness as the exponent.
                const double exponent = m.roughness != 0 ? 1 / m.roughness : 0;
                if (cosH > 0) lit += highlight * (m.specular * std::pow(cosH, exponent));
            }
        }
    }
    if (m.irid > 0) lit *= Iridescence(m, l, eye, s.n, p);
    return lit;
}

RGB RenderScene::Reflected(const ShadeLayer &s, const SurfaceInteraction &si, const Vec3 &eye,
                           const Normal3 &raw, const PathState &path, TraceContext &ctx) const {
    Vec3 d = eye - s.n * (2 * Dot(eye, s.n));
    // A perturbed normal may reflect the ray into the surface: POV-Ray reflects it by the
    // raw normal instead, or once more by it.
    if (Dot(d, raw) < 0) {
        d = Dot(d, s.n) < 0 ? eye - raw * (2 * Dot(eye, raw)) : d - raw * (2 * Dot(d, raw));
        d = Normalize(d);
    }
    ++ctx.stats.reflectionRays;
    PathState next = path;
    next.depth = path.depth + 1;
    next.weight = s.reflectionWeight;
    next.reflected = true;
    RGB seen = Li({OffsetOrigin(si, d), d}, next, ctx);
    const Material &m = *s.m;
    if (m.irid > 0) seen *= Iridescence(m, d, eye, s.n, si.p);
    if (m.reflectionExponent != 1) {
        const double e = 1 / m.reflectionExponent;
        auto raise = [e](double v) { return v > 0 ? std::pow(v, e) : 0.0; };
        seen = {raise(seen.r), raise(seen.g), raise(seen.b)};
    }
    return seen;
}

RGB RenderScene::Shade(const Ray &r, const SurfaceInteraction &si, const PathState &path,
                       TraceContext &ctx) const {
    static const Material kDefault;
    // The object's material: its interior (ior, fading) and flags; the texture shaded is its
    // interior_texture where the ray meets the back of the surface.
    const Material &object = si.material ? *si.material : kDefault;
    auto shade = [&](const Material &t, const Point3 &at) {
        return ShadeTexture(r, si, object, t, at, path, ctx);
    };
    if (object.blend) {
        // Textures blended over the surface (a blob's components'), each shaded whole; those
        // of weight below adc_bailout are skipped (POV-Ray's ComputeTextureColour).
        std::vector<WeightedTexture> textures;
        object.blend->At(si.p, textures);
        if (!textures.empty()) {
            RGB c;
            for (const WeightedTexture &w : textures)
                if (w.weight >= adcBailout_) c += Textured(*w.texture, si.p, shade) * w.weight;
            return c;
        }
    }
    const Material &top = object.inside && Dot(si.n, r.d) > 0 ? *object.inside : object;
    if (!top.textureMap) {
        // Most surfaces: one layer with the surface's own normal and no reflection.
        if (top.under.empty() && !top.normal && !top.Reflects())
            return ShadePlain(r, si, object, top, path, ctx);
        return ShadeTexture(r, si, object, top, si.p, path, ctx);
    }
    return Textured(top, si.p, shade);
}

template <bool kOneLayer>
RGB RenderScene::Lit(RGB c, const ShadeLayer *layers, size_t count, const SurfaceInteraction &si,
                     const Material &object, const Vec3 &eye, const PathState &path,
                     TraceContext &ctx) const {
    using Layer = ShadeLayer;
    if constexpr (kOneLayer) count = 1;
    for (size_t li = 0; li < lights_.size(); ++li) {
        const LightDesc &light = lights_[li];
        const LightRay ray = TowardsLight(light, si.p);
        if (!(ray.distance > 0) || ray.attenuation < kPovEpsilon) continue;
        const Vec3 &l = ray.direction;
        // Lit from its side of the layer, or from behind by a backside diffuse.
        auto facing = [&](const Layer &s) {
            return s.lit &&
                   (Dot(s.n, l) >= kPovEpsilon || s.m->diffuseBack != 0 || object.doubleIlluminate);
        };
        if (std::none_of(layers, layers + count, facing)) continue;
        RGB lightColor = light.color * ray.attenuation;
        if (!light.shadowless) {
            lightColor = light.IsArea() ? AreaShadowed(si, light, lightColor, path, ctx)
                                        : Shadowed(si, si.p + l * ray.distance, lightColor, int(li),
                                                   true, path, ctx);
        }
        if (lightColor.IsBlack()) continue;
        for (size_t i = 0; i < count; ++i) {
            const Layer &s = layers[i];
            if (!facing(s)) continue;
            c += LayerLight(s, light, lightColor, l, eye, si.p, li, object.doubleIlluminate) *
                 s.filter;
        }
    }
    return c;
}

RGB RenderScene::ShadePlain(const Ray &r, const SurfaceInteraction &si, const Material &object,
                            const Material &top, const PathState &path, TraceContext &ctx) const {
    const ColorFT pigment = SurfaceColor(top, si.p, si);
    if (pigment.filter != 0 || pigment.transmit != 0)
        return ShadeTexture(r, si, object, top, si.p, path, ctx);
    const Vec3 eye = Normalize(r.d);
    const Normal3 raw = FaceForward(si.n, -eye);  // POV-Ray shades facing the viewer
    const bool lit =
        top.diffuse != 0 || top.diffuseBack != 0 || top.phong != 0 || top.specular != 0;
    const ShadeLayer layer{&top, raw, pigment, 1, RGB{1, 1, 1}, RGB{}, path.weight, lit};
    const RGB own = pigment.rgb * (ambientLight_ * top.ambient + top.emission);
    return lit ? Lit<true>(own, &layer, 1, si, object, eye, path, ctx) : own;
}

RGB RenderScene::ShadeTexture(const Ray &r, const SurfaceInteraction &si, const Material &object,
                              const Material &top, const Point3 &at, const PathState &path,
                              TraceContext &ctx) const {
    const Vec3 eye = Normalize(r.d);
    const Normal3 raw = FaceForward(si.n, -eye);  // POV-Ray shades facing the viewer
    // The texture's layers, top first (POV-Ray's ComputeLightedTexture): each shows where the
    // ones above it let light through, with its own normal, pigment and finish. The layers below
    // stop counting once too little light gets to them.
    using Layer = ShadeLayer;
    static_assert(std::is_trivially_destructible_v<Layer>);
    // Room for a few layers on the stack, constructed as they are reached (most textures have
    // one; Shade recurses, so its frame stays small), on the heap for more.
    constexpr size_t kInlineLayers = 4;
    alignas(Layer) unsigned char storage[sizeof(Layer) * kInlineLayers];
    std::unique_ptr<Layer[]> more;
    Layer *layers = reinterpret_cast<Layer *>(storage);
    if (top.under.size() >= kInlineLayers) {
        more.reset(new Layer[top.under.size() + 1]);
        layers = more.get();
    }
    size_t count = 0;
    RGB filter{1, 1, 1};
    double trans = 1;
    RGB c;
    for (size_t i = 0; i <= top.under.size() && trans > adcBailout_; ++i) {
        const size_t k = ZS_MUTANT("layer-order") ? top.under.size() - i : i;
        const Material &m = k == 0 ? top : top.under[k - 1];
        // normal { }: the shading normal, perturbed in the pattern's space.
        const Normal3 ln = m.normal ? PerturbedNormal(*m.normal, m.normalFromRender, at, raw) : raw;
        const ColorFT pigment = SurfaceColor(m, at, si);
        const bool lit = m.diffuse != 0 || m.diffuseBack != 0 || m.phong != 0 || m.specular != 0;
        Layer &s = *new (&layers[count++]) Layer{
            &m, ln, pigment, pigment.Opacity(legacyOpacity_), filter, RGB{}, path.weight * trans,
            lit};
        if (m.Reflects()) {
            const double cosI = -Dot(eye, s.n);
            s.reflectivity = Reflectivity(
                m, cosI, m.fresnel ? path.interiors.RelativeIor(object) : 1, s.reflectionWeight);
            if (m.reflectionMetallic != 0)
                s.reflectivity *= MetallicTint(m.reflectionMetallic, cosI, s.pigment.rgb);
        }
        // A transparent surface's own light is scaled by its opacity; its highlights are not.
        c += s.pigment.rgb * (ambientLight_ * m.ambient + m.emission) * (s.opacity) * filter;
        filter *= s.pigment.Transmitted();
        if (m.conserveEnergy)
            filter *= {std::min(1.0, 1 - s.reflectivity.r), std::min(1.0, 1 - s.reflectivity.g),
                       std::min(1.0, 1 - s.reflectivity.b)};
        trans = std::min(1.0, std::abs(filter.Grey()));
    }
    const Normal3 &n = layers[0].n;
    c = Lit<false>(c, layers, count, si, object, eye, path, ctx);

    // POV-Ray traces a secondary ray while fewer than max_trace_level rays are on the path and
    // its weight is above adc_bailout; otherwise it contributes black.
    const bool deeper = path.depth < ctx.maxDepth;
    // The transmitted ray, filtered by what the layers let through and faded by the distance
    // the ray travelled inside this object.
    bool tir = false;
    if (trans > adcBailout_ && deeper && !filter.IsBlack()) {
        const double weight =
            path.weight *
            std::max(std::abs(filter.r), std::max(std::abs(filter.g), std::abs(filter.b)));
        if (weight >= adcBailout_) {
            RGB fade{1, 1, 1};
            if (object.fadeDistance != 0 && path.interiors.Contains(&object))
                fade = Fade(object, Distance(si.p, r.o));
            const RGB through = Transmit(r, si, n, weight, path, ctx, tir);
            c += tir ? fade * through : fade * through * filter;
        }
    }
    // Each layer's reflection; after a total internal reflection (which is the top normal's
    // reflection already) only those of layers with normals of their own.
    for (size_t i = 0; i < count && deeper; ++i) {
        const Layer &s = layers[i];
        if (s.reflectivity.IsBlack() || s.reflectionWeight < adcBailout_) continue;
        if (tir && std::abs(s.n.x - n.x) <= kPovEpsilon && std::abs(s.n.y - n.y) <= kPovEpsilon &&
            std::abs(s.n.z - n.z) <= kPovEpsilon)
            continue;
        c += s.reflectivity * Reflected(s, si, eye, raw, path, ctx);
    }
    return c;
}

std::optional<SurfaceInteraction> RenderScene::Trace(const Ray &r, Stats &stats,
                                                     uint8_t skip) const {
    std::optional<ShapeHit> hit = aggregate_.Intersect(r, 0, kInf, skip);
    if (!hit) return std::nullopt;
    SurfaceInteraction si = hit->leaf->Surface(r, hit->t);
    if (!IsFinite(si.p) || !IsFinite(si.n)) {
        ++stats.nanMisses;
        return std::nullopt;
    }
    ++stats.hits;
    return si;
}

RGB RenderScene::DisplayedDecoded(const RGB &c) const {
    if (gammaOff_) {
        auto decode = [](double v) { return SrgbToLinear(std::max(v, 0.0)); };
        return {decode(c.r), decode(c.g), decode(c.b)};
    }
    auto decode = [&](double v) { return std::pow(std::max(v, 0.0), workingGamma_); };
    return {decode(c.r), decode(c.g), decode(c.b)};
}

RGB RenderScene::Sky(const Ray &r) const {
    if (!sky_) return background_;
    const Vec3 d = Normalize(r.d);
    RGB color, filter{1, 1, 1};
    for (size_t i = sky_->layers.size(); i-- > 0;) {
        const SkyPigment &layer = sky_->layers[i];
        const ColorFT c = layer.pattern
                              ? PigmentColor(*layer.pattern,
                                             layer.pattern->objectFromPattern.ApplyInversePoint(d))
                              : layer.color;
        color += c.rgb * filter * sky_->emission * c.Opacity(false);
        filter *= c.Transmitted();
    }
    return color + background_ * filter;
}

RGB RenderScene::Fogged(const Ray &r, double depth, const RGB &color, const PathState &path) const {
    if (fogs_.empty() || path.interiors.n > 0) return color;
    const Vec3 d = Normalize(r.d);
    const RGB one{1, 1, 1};
    RGB through = one, added;
    for (const FogDesc &f : fogs_) {
        if (!(std::abs(f.distance) > kPovEpsilon)) continue;
        double width = depth, density = 1;
        Point3 mid = r.o + d * (depth / 2);
        if (f.type == 2) {
            // The density integrated along the ray: 1 / (1 + h^2) of the height h over alt.
            const double start = (Dot(r.o, f.up) - f.offset) / f.alt;
            const double end = (Dot(r.o + d * width, f.up) - f.offset) / f.alt;
            if (start <= 0)
                density = end <= 0 ? 1 : (std::atan(end) - start) / (end - start);
            else if (end <= 0)
                density = (std::atan(start) - end) / (start - end);
            else
                density = std::abs(start - end) > kPovEpsilon
                              ? (std::atan(start) - std::atan(end)) / (start - end)
                              : 1 / (start * start + 1);
        }
        if (f.turbulence.x != 0 || f.turbulence.y != 0 || f.turbulence.z != 0) {
            const Point3 p{mid.x * f.turbulence.x, mid.y * f.turbulence.y, mid.z * f.turbulence.z};
            const double k = std::exp(-width / f.distance);
            width *= 1 - k * std::min(1.0, Turbulence(p, {f.octaves, f.omega, f.lambda},
                                                      noiseGenerator_) *
                                               f.turbDepth);
        }
        const double att = std::max(std::exp(-width * density / f.distance), f.color.transmit);
        through *= (one * (1 - f.color.filter) + f.color.rgb * f.color.filter) * att;
        added += f.color.rgb * (1 - att);
    }
    return added + through * color;
}

RGB RenderScene::Rainbowed(const Ray &r, double depth, const RGB &color,
                           const PathState &path) const {
    if (rainbows_.empty() || path.interiors.n > 0) return color;
    const Vec3 d = Normalize(r.d);
    RGB sum;
    int n = 0;
    for (size_t i = 0; i < rainbows_.size(); ++i) {
        const Rainbow &rb = rainbows_[i];
        if (rb.desc.colorMap.empty() || rb.desc.distance == 0 || rb.width == 0) continue;
        // The angle around the antisolar direction from up, within the arc.
        double x = Dot(d, rb.right), y = Dot(d, rb.up);
        const double l = x * x + y * y;
        if (l > 0) y /= std::sqrt(l);
        const double angle = std::abs(std::acos(y));
        if (!(angle <= rb.arc)) continue;
        const double toward = Dot(d, rb.antisolar);
        if (!(toward >= 0)) continue;
        double index = (std::acos(toward) - rb.start) / rb.width;
        if (rb.desc.jitter > 0) index += (2 * Grain(r.o + d, i) - 1) * rb.desc.jitter;
        if (!(index >= 0 && index <= 1 - kPovEpsilon)) continue;
        const ColorFT cr = ColorMapAt(rb.desc.colorMap, index);
        double fade = 0;
        if (rb.falloffWidth > 0 && angle > rb.falloff) {
            fade = (angle - rb.falloff) / rb.falloffWidth;
            fade = (3 - 2 * fade) * fade * fade;
        }
        // What shows of the scene: by depth, at least the colour's transmit (and the fade).
        double k = std::exp(-depth / rb.desc.distance);
        k = std::max(k, fade * (1 - cr.transmit) + cr.transmit);
        const double ki = 1 - k, f = cr.filter * ki;
        sum += color * ((RGB{1, 1, 1} * (1 - f) + cr.rgb * f) * k) + cr.rgb * ki;
        ++n;
    }
    return n > 0 ? sum * (1.0 / n) : color;
}

RGB RenderScene::Li(const Ray &r, const PathState &path, TraceContext &ctx) const {
    std::optional<SurfaceInteraction> si = Trace(r, ctx.stats, path.Skip());
    if (!si) return atmosphere_ ? Atmosphere(r, kMissDepth, Sky(r), path) : Sky(r);
    const RGB c = Shade(r, *si, path, ctx);
    return atmosphere_ ? Atmosphere(r, Distance(si->p, r.o), c, path) : c;
}

RGB RenderScene::CameraSample(const Ray &ray, bool transparent, TraceContext &ctx,
                              std::optional<SurfaceInteraction> &si) const {
    static const PathState camera;  // a camera ray's place on its path
    ++ctx.stats.cameraRays;
    si = Trace(ray, ctx.stats, kNoImage);
    if (!si)
        return transparent   ? RGB()
               : atmosphere_ ? Atmosphere(ray, kMissDepth, Sky(ray), camera)
                             : Sky(ray);
    const RGB c = Shade(ray, *si, camera, ctx);
    return atmosphere_ ? Atmosphere(ray, Distance(si->p, ray.o), c, camera) : c;
}

RGB RenderScene::RenderPixel(int x, int y, const RenderOptions &opt, bool supersampled) const {
    TraceContext ctx{ThreadStats(), std::max(1, opt.maxDepth)};
    if (opt.adaptive.On()) {
        PovAntialiasing aa(opt.adaptive, workingGamma_, gammaOff_);
        auto sample = [&](double fx, double fy) {
            std::optional<SurfaceInteraction> si;
            const RGB c =
                CameraSample(camera_.GenerateRay(fx + 0.5, fy + 0.5), opt.transparent, ctx, si);
            return AaSample{c, !si && opt.transparent ? 1.0 : 0.0};
        };
        const AaSample s = opt.adaptive.method == 1 ? aa.Method1Pixel(x, y, supersampled, sample)
                                                    : aa.Method2Pixel(x, y, sample);
        return Displayed(s.c);
    }
    const int n = std::max(1, opt.antialias);
    RGB sum;
    for (int sy = 0; sy < n; ++sy)
        for (int sx = 0; sx < n; ++sx) {
            std::optional<SurfaceInteraction> si;
            sum += CameraSample(camera_.GenerateRay(x + (sx + 0.5) / n, y + (sy + 0.5) / n), false,
                                ctx, si);
        }
    return Displayed(sum * (1.0 / (n * n)));
}

void RenderScene::RenderAdaptiveBlock(int block, const RenderOptions &opt, const PixelWindow &win,
                                      TraceContext &ctx, PovAntialiasing &aa,
                                      RenderResult &result) const {
    // The blocks of the full image that overlap the window, row by row: a pixel's value is the
    // full render's (method 1's decisions depend on the pixels before it in its block's row).
    constexpr int kB = PovAntialiasing::kBlockSize;
    const int firstX = win.x0 / kB, blocksX = (win.x1 - 1) / kB - firstX + 1;
    const int x0 = (firstX + block % blocksX) * kB, y0 = (win.y0 / kB + block / blocksX) * kB;
    const int x1 = std::min(x0 + kB, opt.width), y1 = std::min(y0 + kB, opt.height);
    const Vec3 forward = Normalize(camera_.Direction());
    auto inWindow = [&](int x, int y) {
        return x >= win.x0 && x < win.x1 && y >= win.y0 && y < win.y1;
    };
    auto ray = [&](double fx, double fy) {
        double shift = 0;
        if (ZS_MUTANT("pixel-column") && std::floor(fx + 0.5) == opt.width / 2)
            shift = ZS_MUTANT_AMOUNT();
        return camera_.GenerateRay(fx + 0.5 + shift, fy + 0.5);
    };
    auto sample = [&](double fx, double fy) {
        std::optional<SurfaceInteraction> si;
        const RGB c = CameraSample(ray(fx, fy), opt.transparent, ctx, si);
        return AaSample{c, !si && opt.transparent ? 1.0 : 0.0};
    };
    // The geometry outputs: the pixel's centre ray.
    auto geometry = [&](int x, int y, const Ray &r, const std::optional<SurfaceInteraction> &si) {
        const int ox = x - win.x0, oy = y - win.y0;
        result.mask.At(ox, oy)[0] = si ? 1.f : 0.f;
        if (!si) return;
        result.depth.At(ox, oy)[0] = float(Distance(si->p, r.o));
        result.cameraDepth.At(ox, oy)[0] = float(Dot(si->p - r.o, forward));
        const Vec3 nn = FaceForward(si->n, -r.d);
        float *np = result.normal.At(ox, oy);
        np[0] = float(nn.x);
        np[1] = float(nn.y);
        np[2] = float(nn.z);
    };
    if (opt.adaptive.method == 1) {
        auto centre = [&](int x, int y) {
            std::optional<SurfaceInteraction> si;
            const Ray r = ray(x, y);
            const RGB c = CameraSample(r, opt.transparent, ctx, si);
            if (opt.geometry && inWindow(x, y)) geometry(x, y, r, si);
            return AaSample{c, !si && opt.transparent ? 1.0 : 0.0};
        };
        aa.Method1(x0, y0, x1, y1, centre, sample);
    } else {
        aa.Method2(x0, y0, x1, y1, sample);
        if (opt.geometry)
            for (int y = std::max(y0, win.y0); y < std::min(y1, win.y1); ++y)
                for (int x = std::max(x0, win.x0); x < std::min(x1, win.x1); ++x) {
                    const Ray r = ray(x, y);
                    geometry(x, y, r, Trace(r, ctx.stats, kNoImage));
                }
    }
    for (int y = std::max(y0, win.y0); y < std::min(y1, win.y1); ++y)
        for (int x = std::max(x0, win.x0); x < std::min(x1, win.x1); ++x) {
            const AaSample &s = aa.Result(x, y);
            const RGB shown = Displayed(s.c);
            const int ox = x - win.x0, oy = y - win.y0;
            float *pix = result.beauty.At(ox, oy);
            pix[0] = float(shown.r);
            pix[1] = float(shown.g);
            pix[2] = float(shown.b);
            if (opt.transparent) pix[3] = float(1 - s.transmit);
            if (opt.adaptive.method == 1)
                result.supersampled[size_t(oy) * win.Width() + ox] = aa.Supersampled(x, y);
        }
}

RenderResult RenderScene::Render(const RenderOptions &opt) const {
    auto start = std::chrono::steady_clock::now();
    RenderResult result;
    // The camera always sees the full image; a crop only picks which of its pixels are traced.
    const PixelWindow win = opt.crop.value_or(PixelWindow{0, 0, opt.width, opt.height});
    const int w = win.Width(), h = win.Height();
    result.beauty = Image(w, h, opt.transparent ? 4 : 3);
    if (opt.geometry) {
        result.depth = Image(w, h, 1);
        result.cameraDepth = Image(w, h, 1);
        result.normal = Image(w, h, 3);
        result.mask = Image(w, h, 1);
    }
    const bool adaptive = opt.adaptive.On();
    if (adaptive && opt.adaptive.method == 1) result.supersampled.assign(size_t(w) * h, 0);
    // Tiles of the window; with POV-Ray's antialiasing, the blocks of the full image that overlap
    // it (RenderAdaptiveBlock).
    constexpr int kB = PovAntialiasing::kBlockSize;
    const int tilesX =
        adaptive ? (win.x1 - 1) / kB - win.x0 / kB + 1 : (w + kTileSize - 1) / kTileSize;
    const int tilesY =
        adaptive ? (win.y1 - 1) / kB - win.y0 / kB + 1 : (h + kTileSize - 1) / kTileSize;
    const int tileCount = tilesX * tilesY;
    int threads = opt.threads > 0 ? opt.threads : int(std::thread::hardware_concurrency());
    threads = std::max(1, std::min(threads, tileCount));
    result.threads = threads;
    const int n = std::max(1, opt.antialias);
    // Planar depth: for a perspective ray from the location, and for an orthographic ray from the
    // image plane along the forward axis, it is the hit's offset from the origin along that axis.
    const Vec3 forward = Normalize(camera_.Direction());

    std::atomic<int> nextTile{0};
    std::mutex statsMutex;
    Progress progress(opt.progress, tileCount);

    auto worker = [&]() {
        Stats &stats = ThreadStats();
        Stats before = stats;  // this thread may have rendered before; report only this render
        TraceContext ctx{stats, std::max(1, opt.maxDepth)};
        std::optional<PovAntialiasing> aa;
        if (adaptive) aa.emplace(opt.adaptive, workingGamma_, gammaOff_);
        // An interrupt (SIGINT, SIGTERM) stops the workers between tiles; the caller unwinds.
        auto pastDeadline = [&] {
            return opt.deadline && std::chrono::steady_clock::now() > *opt.deadline;
        };
        for (int tile;
             !InterruptSignal() && !pastDeadline() && (tile = nextTile.fetch_add(1)) < tileCount;) {
            if (adaptive) {
                RenderAdaptiveBlock(tile, opt, win, ctx, *aa, result);
                progress.TileDone();
                continue;
            }
            // (x, y): the pixel in the output image; (px, py): the same pixel in the full image.
            int x0 = (tile % tilesX) * kTileSize, y0 = (tile / tilesX) * kTileSize;
            for (int y = y0; y < std::min(y0 + kTileSize, h); ++y)
                for (int x = x0; x < std::min(x0 + kTileSize, w); ++x) {
                    const int px = win.x0 + x, py = win.y0 + y;
                    RGB sum;
                    double depthSum = 0, cameraDepthSum = 0, covered = 0;
                    Vec3 normalSum;
                    for (int sy = 0; sy < n; ++sy)
                        for (int sx = 0; sx < n; ++sx) {
                            double shift = 0;
                            if (ZS_MUTANT("pixel-column") && px == opt.width / 2)
                                shift = ZS_MUTANT_AMOUNT();
                            Ray ray = camera_.GenerateRay(px + (sx + 0.5) / n + shift,
                                                          py + (sy + 0.5) / n);
                            std::optional<SurfaceInteraction> si;
                            sum += CameraSample(ray, opt.transparent, ctx, si);
                            if (!si) continue;
                            covered += 1;
                            if (opt.geometry) {
                                // Along the ray from its origin: POV-Ray's depth (its fog's).
                                depthSum += Distance(si->p, ray.o);
                                cameraDepthSum += Dot(si->p - ray.o, forward);
                                normalSum += FaceForward(si->n, -ray.d);
                            }
                        }
                    double inv = 1.0 / (n * n);
                    float *pix = result.beauty.At(x, y);
                    const RGB shown = Displayed(sum * inv);
                    pix[0] = float(shown.r);
                    pix[1] = float(shown.g);
                    pix[2] = float(shown.b);
                    if (opt.transparent) pix[3] = float(covered * inv);
                    if (opt.geometry) {
                        result.mask.At(x, y)[0] = float(covered * inv);
                        if (covered > 0) {
                            result.depth.At(x, y)[0] = float(depthSum / covered);
                            result.cameraDepth.At(x, y)[0] = float(cameraDepthSum / covered);
                            Vec3 nn = LengthSquared(normalSum) > 0 ? Normalize(normalSum) : Vec3{};
                            float *np = result.normal.At(x, y);
                            np[0] = float(nn.x);
                            np[1] = float(nn.y);
                            np[2] = float(nn.z);
                        }
                    }
                }
            progress.TileDone();
        }
        std::lock_guard<std::mutex> lock(statsMutex);
        result.stats.Merge(stats - before);
    };

    if (threads == 1) {
        worker();
    } else {
        std::vector<std::thread> pool;
        for (int i = 0; i < threads; ++i) pool.emplace_back(worker);
        for (auto &t : pool) t.join();
    }
    ThrowIfInterrupted("rendering");
    result.stoppedAtDeadline = nextTile.load() < tileCount;
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (uint64_t n = result.stats.isoLimitRays; n > 0) {
        const Limits &l = objects_.limits;
        result.warnings.push_back(
            "warning: " + std::to_string(n) + " ray" + (n == 1 ? "" : "s") +
            " hit the isosurface subdivision limit (iso_depth = " + std::to_string(l.isoDepth) +
            ", iso_pieces = " + std::to_string(l.isoPieces) +
            "): a feature thinner than that may be missing there; --limit iso_depth=N or "
            "iso_pieces=N changes it");
    }
    return result;
}

}  // namespace zs
