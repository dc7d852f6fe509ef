#include "core/render/render.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <thread>

#include "core/mutation.h"
#include "core/render/interrupt.h"
#include "core/render/pattern.h"
#include "core/shapes/csg.h"

namespace zs {

namespace {

constexpr int kTileSize = 16;
// POV-Ray skips lights at grazing incidence: cos < EPSILON (1e-10) contributes nothing.
constexpr double kPovEpsilon = 1e-10;

// Where secondary rays start: the hit moved off the surface, to the side `towards` points to, by
// its error bound (pbrt's OffsetRayOrigin idea, with the shape's own bound).
Point3 OffsetOrigin(const SurfaceInteraction &si, const Vec3 &towards) {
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
void AddSplittingUnions(const Shape *s, std::vector<const Shape *> &out) {
    if (const auto *csg = dynamic_cast<const Csg *>(s); csg && csg->GetOp() == Csg::Op::Union) {
        for (const auto &c : csg->Children()) AddSplittingUnions(c.get(), out);
        return;
    }
    out.push_back(s);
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
      adcBailout_(scene.settings.adcBailout) {
    for (const Material &m : objects_.materials) anyTransparent_ |= m.Transparent();
    for (const auto &s : objects_.shapes) AddSplittingUnions(s.get(), elements_);
    aggregate_ = Aggregate(elements_);
}

bool RenderScene::SurfaceBetween(const Point3 &a, const Point3 &b) const {
    // Per element, not for the scene as a whole: from inside one object of a split union, the
    // surface of another one is still a crossing.
    for (const Shape *s : elements_)
        if (s->Inside(a) != s->Inside(b)) return true;
    return false;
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
    return Trace(r, ThreadStats());
}

RGB RenderScene::LightReaching(const SurfaceInteraction &si, const Vec3 &toLight,
                               const LightDesc &light, int li, const PathState &path,
                               TraceContext &ctx) const {
    ++ctx.stats.shadowRays;
    Point3 o = OffsetOrigin(si, toLight);
    const Shape **cached = ctx.LastOccluder(path.depth, li);
    if (!anyTransparent_) {
        const Ray shadow{o, light.position - o};
        if (cached && *cached && (*cached)->Occluded(shadow, 0, 1)) return {};
        if (cached) *cached = nullptr;  // a lit point: the next one is likely lit too
        if (aggregate_.Occluded(shadow, 0, 1, cached)) return {};
        return light.color;
    }
    // Through transparent objects: every surface the segment crosses filters the light by what
    // its pigment transmits there (and by the fade of an interior the lit point's ray is in),
    // until an opaque one stops it. No refraction, no caustics: POV-Ray's filtered shadows.
    RGB filter = light.color;
    for (int crossings = 0; crossings < 64; ++crossings) {
        const Ray shadow{o, light.position - o};
        const std::optional<ShapeHit> hit = aggregate_.Intersect(shadow, 0, 1);
        if (!hit) return filter;
        const SurfaceInteraction at = hit->leaf->Surface(shadow, hit->t);
        if (!IsFinite(at.p) || !IsFinite(at.n)) return filter;
        static const Material kDefault;
        const Material &m = at.material ? *at.material : kDefault;
        const RGB through = MaterialColor(m, at.p).Transmitted();
        if (through.IsBlack()) return {};
        filter *= through;
        if (m.fadeDistance != 0 && m.fadePower > 0 && path.interiors.Contains(&m))
            filter *= Fade(m, Distance(at.p, o));
        if (filter.Max() < 1e-10) return {};
        o = OffsetOrigin(at, shadow.d);
    }
    return {};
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
        const Vec3 refl = d + n * (2 * cosI);
        ++ctx.stats.reflectionRays;
        return Li({OffsetOrigin(si, refl), refl}, next, ctx);
    }
    const Vec3 t = d * ior + n * (ior * cosI - std::sqrt(k));
    ++ctx.stats.transmittedRays;
    return Li({OffsetOrigin(si, t), t}, next, ctx);
}

RGB RenderScene::Shade(const Ray &r, const SurfaceInteraction &si, const PathState &path,
                       TraceContext &ctx) const {
    static const Material kDefault;
    const Material &m = si.material ? *si.material : kDefault;
    Vec3 eye = Normalize(r.d);
    Normal3 n = FaceForward(si.n, -eye);  // POV-Ray shades with the normal facing the viewer
    const ColorFT pigment = MaterialColor(m, si.p);
    const RGB &color = pigment.rgb;
    // A transparent surface's own light is scaled by its opacity; its highlights are not.
    const double opacity = pigment.Opacity(legacyOpacity_);
    RGB c = color * ambientLight_ * (m.ambient * opacity);

    for (size_t li = 0; li < lights_.size(); ++li) {
        const LightDesc &light = lights_[li];
        Vec3 toLight = light.position - si.p;
        double dist = Length(toLight);
        if (!(dist > 0)) continue;
        Vec3 l = toLight / dist;
        double cosL = Dot(n, l);
        if (cosL < kPovEpsilon) continue;
        if (m.diffuse == 0 && m.phong == 0 && m.specular == 0) continue;
        const RGB lightColor = LightReaching(si, toLight, light, int(li), path, ctx);
        if (lightColor.IsBlack()) continue;

        double intensity =
            m.diffuse * opacity * (m.brilliance != 1 ? std::pow(cosL, m.brilliance) : cosL);
        RGB lit = color * lightColor * intensity;
        if (m.phong > 0) {
            Vec3 reflected = eye - n * (2 * Dot(eye, n));
            double cosR = Dot(reflected, l);
            if (cosR > 0 && (m.phongSize < 60 || cosR > 0.0008))
                lit += lightColor * (m.phong * std::pow(cosR, m.phongSize));
        }
        if (m.specular > 0) {
            Vec3 halfway = (l - eye) * 0.5;
            double len = Length(halfway);
            if (len > 0) {
                double cosH = Dot(halfway, n) / len;
                // POV-Ray stores 1 / roughness as the exponent.
                double exponent = m.roughness != 0 ? 1 / m.roughness : 0;
                if (cosH > 0) lit += lightColor * (m.specular * std::pow(cosH, exponent));
            }
        }
        c += lit;
    }

    // POV-Ray traces a secondary ray while fewer than max_trace_level rays are on the path and
    // its weight is above adc_bailout; otherwise it contributes black.
    const bool deeper = path.depth < ctx.maxDepth;
    // The transmitted ray, filtered by what the pigment lets through and faded by the distance
    // the ray travelled inside this object.
    const RGB filter = pigment.Transmitted();
    const double trans = std::min(1.0, std::abs(filter.Grey()));
    bool tir = false;
    if (trans > adcBailout_ && deeper && !filter.IsBlack()) {
        const double weight =
            path.weight *
            std::max(std::abs(filter.r), std::max(std::abs(filter.g), std::abs(filter.b)));
        if (weight >= adcBailout_) {
            RGB fade{1, 1, 1};
            if (m.fadeDistance != 0 && path.interiors.Contains(&m))
                fade = Fade(m, Distance(si.p, r.o));
            const RGB through = Transmit(r, si, n, weight, path, ctx, tir);
            c += tir ? fade * through : fade * through * filter;
        }
    }
    if (m.reflection > 0 && deeper && !tir) {
        const double weight = path.weight * m.reflection;
        if (weight >= adcBailout_) {
            Vec3 d = eye - n * (2 * Dot(eye, n));
            ++ctx.stats.reflectionRays;
            PathState next = path;
            next.depth = path.depth + 1;
            next.weight = weight;
            c += Li({OffsetOrigin(si, d), d}, next, ctx) * m.reflection;
        }
    }
    return c;
}

std::optional<SurfaceInteraction> RenderScene::Trace(const Ray &r, Stats &stats) const {
    std::optional<ShapeHit> hit = aggregate_.Intersect(r, 0, kInf);
    if (!hit) return std::nullopt;
    SurfaceInteraction si = hit->leaf->Surface(r, hit->t);
    if (!IsFinite(si.p) || !IsFinite(si.n)) {
        ++stats.nanMisses;
        return std::nullopt;
    }
    ++stats.hits;
    return si;
}

RGB RenderScene::Li(const Ray &r, const PathState &path, TraceContext &ctx) const {
    std::optional<SurfaceInteraction> si = Trace(r, ctx.stats);
    return si ? Shade(r, *si, path, ctx) : background_;
}

RGB RenderScene::RenderPixel(int x, int y, const RenderOptions &opt) const {
    TraceContext ctx{ThreadStats(), std::max(1, opt.maxDepth)};
    const int n = std::max(1, opt.antialias);
    RGB sum;
    for (int sy = 0; sy < n; ++sy)
        for (int sx = 0; sx < n; ++sx) {
            Ray ray = camera_.GenerateRay(x + (sx + 0.5) / n, y + (sy + 0.5) / n);
            std::optional<SurfaceInteraction> si = Trace(ray, ctx.stats);
            sum += si ? Shade(ray, *si, PathState{}, ctx) : background_;
        }
    return sum * (1.0 / (n * n));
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
    const int tilesX = (w + kTileSize - 1) / kTileSize, tilesY = (h + kTileSize - 1) / kTileSize;
    const int tileCount = tilesX * tilesY;
    int threads = opt.threads > 0 ? opt.threads : int(std::thread::hardware_concurrency());
    threads = std::max(1, std::min(threads, tileCount));
    result.threads = threads;
    const int n = std::max(1, opt.antialias);
    const RGB background = opt.transparent ? RGB() : background_;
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
        // An interrupt (SIGINT, SIGTERM) stops the workers between tiles; the caller unwinds.
        auto pastDeadline = [&] {
            return opt.deadline && std::chrono::steady_clock::now() > *opt.deadline;
        };
        for (int tile;
             !InterruptSignal() && !pastDeadline() && (tile = nextTile.fetch_add(1)) < tileCount;) {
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
                            ++stats.cameraRays;
                            std::optional<SurfaceInteraction> si = Trace(ray, stats);
                            if (!si) {
                                sum += background;
                                continue;
                            }
                            sum += Shade(ray, *si, PathState{}, ctx);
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
                    pix[0] = float(sum.r * inv);
                    pix[1] = float(sum.g * inv);
                    pix[2] = float(sum.b * inv);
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
