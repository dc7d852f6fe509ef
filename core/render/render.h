// The renderer: POV-Ray 3.7's classic Whitted model (ambient, diffuse with brilliance, phong,
// specular, reflection, filter/transmit with refraction and fading; point lights with shadows
// filtered by transparent objects; trace.cpp), on tiles over a thread pool.
// Every pixel depends only on its own samples, so the image is identical for any thread count.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/build/build.h"
#include "core/math/stats.h"
#include "core/model/scene.h"
#include "core/render/aggregate.h"
#include "core/render/camera.h"
#include "core/render/image_io.h"

namespace zs {

class PovAntialiasing;  // core/render/antialias.h

// How a render reports progress on stderr.
enum class ProgressStyle {
    None,
    Bar,    // a bar redrawn in place, only when stderr is a terminal
    Lines,  // "progress DONE TOTAL" (tiles), one flushed line per finished tile, for a parent
            // process
};

// A window of the full image in pixels: x0 <= x < x1, y0 <= y < y1, y down from the top.
struct PixelWindow {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    int Width() const { return x1 - x0; }
    int Height() const { return y1 - y0; }
};

struct RenderOptions {
    int width = 320, height = 240;  // the full image, as the camera sees it
    int antialias = 1;              // n: an n x n grid of samples per pixel
    // POV-Ray's antialiasing (core/render/antialias.h); when on, instead of the grid. The
    // geometry outputs then come from each pixel's centre ray.
    AdaptiveAntialias adaptive;
    int maxDepth = 5;  // reflection depth limit (POV-Ray's max_trace_level)
    int threads = 0;   // 0: all cores
    ProgressStyle progress = ProgressStyle::None;
    bool geometry = false;  // also fill depth, cameraDepth, normal and mask
    // The background contributes RGB 0 and alpha 0: the beauty image is premultiplied RGBA with
    // alpha = covered fraction (a transparent film).
    bool transparent = false;
    // Render only this window (inside the full image, non-empty); the result has the window's size
    // and its pixels equal the full render's. Check it with ValidateCrop first.
    std::optional<PixelWindow> crop;
    // Stop between tiles once this time is past (RenderResult::stoppedAtDeadline); the tiles not
    // rendered are black.
    std::optional<std::chrono::steady_clock::time_point> deadline;
};

// An empty string if `crop` is a non-empty window inside a width x height image, else why not.
std::string ValidateCrop(const PixelWindow &crop, int width, int height);

// Geometry outputs, averaged over the samples that hit (0 where nothing is hit):
// depth: distance along the camera ray from its origin to the hit (the camera location for a
// perspective camera, the ray's point on the image plane for an orthographic one: POV-Ray's ray
// depth, which its fog measures); cameraDepth: planar depth, the distance along the camera's
// unit forward axis from the location (perspective) or from the image plane (orthographic, i.e.
// along the ray); normal: unit normal facing the camera; mask: covered fraction.
struct RenderResult {
    Image beauty;  // linear RGB, or premultiplied RGBA with options.transparent
    Image depth, cameraDepth, normal, mask;
    Stats stats;
    double seconds = 0;
    int threads = 1;
    // "warning: ..." lines about the render (a limit that was reached), for the caller to print.
    std::vector<std::string> warnings;
    bool stoppedAtDeadline = false;  // RenderOptions::deadline came before the last tile
    // With POV-Ray's antialiasing method 1: 1 for each pixel (row by row) that was supersampled.
    std::vector<uint8_t> supersampled;
};

// A scene ready to trace: shapes, materials, lights and camera.
class RenderScene {
  public:
    // runSolver: the solver for objects that name none. Throws SceneError.
    RenderScene(const SceneDesc &scene, const std::string &runSolver, int width, int height);

    RenderResult Render(const RenderOptions &options) const;

    // The beauty value of one pixel, exactly as Render() computes it (for arbitration). With
    // POV-Ray's antialiasing method 1 a pixel depends on its neighbours, so the caller says
    // whether Render() supersampled it (RenderResult::supersampled).
    RGB RenderPixel(int x, int y, const RenderOptions &options, bool supersampled = false) const;

    // One camera ray's first hit (for tests and arbitration); nullopt for a miss.
    std::optional<SurfaceInteraction> FirstHit(const Ray &r) const;
    const Camera &GetCamera() const { return camera_; }
    // Does some object's surface cross the segment from a to b? Decided by the objects' Inside()
    // alone (point evaluations of F, no root finding): true iff one of them is inside at one end
    // and not at the other, i.e. its surface crosses the segment an odd number of times. It
    // checks a hit independently of the intersection code (arbitration, validate/retrace.h).
    bool SurfaceBetween(const Point3 &a, const Point3 &b) const;
    // How many of the scene's top-level objects (unions split) have a surface crossing the
    // segment, by Inside() alone as above: two or more at a hit are coincident surfaces, where
    // which object a renderer shows is a matter of rounding (arbitration of beauty images).
    int SurfacesBetween(const Point3 &a, const Point3 &b) const;
    // Which way ray r's first hit's outward normal n points, by the primitive's own Inside()
    // alone (CSG reports the primitive it hit, whose normal is its own): +1 out of it (inside at
    // p - h n, outside at p + h n), -1 into it, 0 for a miss or undecided. h is a
    // hundred-thousandth of the distance and an eighth of that (each above the hit's error
    // bound), and both must agree: a wall or a gap thinner than h, a primitive with no inside,
    // or a mesh (Shape::NormalFollowsInside), leaves it undecided. It checks the normals' sign,
    // which images that face normals to the viewer cannot show (compare's normal check).
    int NormalOrientation(const Ray &r) const;

  private:
    struct TraceContext {
        Stats &stats;
        int maxDepth;
        // The shape that last blocked a shadow ray to each light, per ray depth (POV-Ray's
        // shadow cache): neighbouring pixels are mostly shadowed by the same object, and testing
        // it first skips the BVH. It changes only the order of the tests, never the answer.
        static constexpr int kCachedLights = 16, kCachedDepths = 4;
        const Shape *lastOccluder[kCachedDepths][kCachedLights] = {};
        const Shape **LastOccluder(int depth, int light) {
            return depth <= kCachedDepths && light < kCachedLights ? &lastOccluder[depth - 1][light]
                                                                   : nullptr;
        }
    };
    // The interiors a ray is inside, innermost last (POV-Ray's interior list): what a
    // transmitted ray refracts by and fades in. Past kMax nested interiors the deeper ones are
    // not recorded.
    struct Interiors {
        static constexpr int kMax = 16;
        const Material *m[kMax] = {};
        int n = 0;
        bool Contains(const Material *x) const {
            for (int i = 0; i < n; ++i)
                if (m[i] == x) return true;
            return false;
        }
        const Material *Innermost() const { return n ? m[n - 1] : nullptr; }
        void Push(const Material *x) {
            if (n < kMax) m[n++] = x;
        }
        // POV-Ray's ComputeRelativeIOR: the ior ratio across m's surface that Fresnel
        // reflection sees.
        double RelativeIor(const Material &x) const {
            if (n == 0) return x.ior;
            if (Contains(&x)) return n == 1 ? 1 / x.ior : Innermost()->ior / x.ior;
            return x.ior / Innermost()->ior;
        }
        bool Remove(const Material *x) {
            for (int i = n; i-- > 0;)
                if (m[i] == x) {
                    for (int j = i; j + 1 < n; ++j) m[j] = m[j + 1];
                    --n;
                    return true;
                }
            return false;
        }
    };
    // A ray's place on its path: how many rays are on it (this one included; a camera ray has
    // depth 1), the weight of its contribution to the pixel (POV-Ray's adc_bailout prunes rays
    // below it), and the interiors it travels in.
    struct PathState {
        int depth = 1;
        double weight = 1;
        Interiors interiors;
        bool reflected = false;  // a reflection on the path: no_reflection objects are skipped
        uint8_t Skip() const { return reflected ? kNoReflection : kNoImage; }
    };
    std::optional<SurfaceInteraction> Trace(const Ray &r, Stats &stats, uint8_t skip = 0) const;
    // A camera ray's colour as computed (before Displayed), with the fogs and the sky; si gets
    // its hit (nullopt for a miss). transparent: a miss is the transparent film's black.
    RGB CameraSample(const Ray &ray, bool transparent, TraceContext &ctx,
                     std::optional<SurfaceInteraction> &si) const;
    // Render() with POV-Ray's antialiasing, for the blocks overlapping window `win`.
    void RenderAdaptiveBlock(int block, const RenderOptions &opt, const PixelWindow &win,
                             TraceContext &ctx, PovAntialiasing &aa, RenderResult &result) const;
    RGB Li(const Ray &r, const PathState &path, TraceContext &ctx) const;
    RGB Shade(const Ray &r, const SurfaceInteraction &si, const PathState &path,
              TraceContext &ctx) const;
    // Shade's work for one plain texture `top` of `object` (a patterned texture's leaf), its
    // patterns evaluated at render-space point `at` (the hit, or where a patterned texture's
    // turbulence moved it; lighting stays at the hit).
    RGB ShadeTexture(const Ray &r, const SurfaceInteraction &si, const Material &object,
                     const Material &top, const Point3 &at, const PathState &path,
                     TraceContext &ctx) const;
    // ShadeTexture for a plain texture (one layer, the surface's own normal, no reflection)
    // where its pigment is opaque: its own light and the lights', as ShadeTexture gives them,
    // without the bookkeeping of layers, transmission and reflections.
    RGB ShadePlain(const Ray &r, const SurfaceInteraction &si, const Material &object,
                   const Material &top, const PathState &path, TraceContext &ctx) const;
    // One texture layer at a hit, as Shade lights it.
    struct ShadeLayer {
        const Material *m;
        Normal3 n;  // the layer's shading normal (its normal { } perturbs it)
        ColorFT pigment;
        double opacity;    // the share of the layer's own light
        RGB filter;        // what the layers above let through
        RGB reflectivity;  // of this layer's reflection, and its ray's weight
        double reflectionWeight;
        bool lit;  // has a diffuse, phong or specular term
    };
    // c plus what the scene's lights bring to the layers (each filtered by those above it) at si.
    // kOneLayer: count is 1 (the shading of a plain texture, compiled apart).
    template <bool kOneLayer>
    RGB Lit(RGB c, const ShadeLayer *layers, size_t count, const SurfaceInteraction &si,
            const Material &object, const Vec3 &eye, const PathState &path,
            TraceContext &ctx) const;
    // Light `l` brings to layer s (unfiltered): diffuse (a backside diffuse's from behind, or
    // by |cos| when twoSided), phong and specular highlights tinted by metallic, the whole
    // tinted by irid (POV-Ray's ComputeOneDiffuseLight).
    RGB LayerLight(const ShadeLayer &s, const LightDesc &light, const RGB &lightColor,
                   const Vec3 &l, const Vec3 &eye, const Point3 &p, size_t li, bool twoSided) const;
    // Layer s's reflected ray's colour, tinted by irid and raised to 1/exponent (POV-Ray's
    // ComputeReflection).
    RGB Reflected(const ShadeLayer &s, const SurfaceInteraction &si, const Vec3 &eye,
                  const Normal3 &raw, const PathState &path, TraceContext &ctx) const;
    // `color` as it reaches the hit from `target` along the segment between them: black where
    // an opaque object blocks it, filtered by the transparent ones it crosses (POV-Ray's
    // filtered shadows). cache: light li's shadow cache applies (point lights).
    RGB Shadowed(const SurfaceInteraction &si, const Point3 &target, RGB color, int li, bool cache,
                 const PathState &path, TraceContext &ctx) const;
    // Shadowed where some material lets light through: every surface the segment from o crosses.
    RGB ShadowedThrough(Point3 o, const Point3 &target, RGB color, const PathState &path) const;
    // An area light's shadow: the average over its grid of points (POV-Ray's adaptive
    // subdivision: corners first, a cell split while its corners differ or below `adaptive`).
    RGB AreaShadowed(const SurfaceInteraction &si, const LightDesc &light, RGB color,
                     const PathState &path, TraceContext &ctx) const;
    // The transmitted ray's colour at a transparent surface (POV-Ray's ComputeRefraction):
    // straight on where the two sides' iors agree, refracted otherwise; tir is set on total
    // internal reflection (the colour is then the reflected ray's).
    RGB Transmit(const Ray &r, const SurfaceInteraction &si, const Normal3 &n, double weight,
                 const PathState &path, TraceContext &ctx, bool &tir) const;

    // finish { irid }: the thin film's tint of light arriving along l, seen along eye (POV-Ray's
    // ComputeIridColour, with the scene's irid_wavelength).
    RGB Iridescence(const Material &m, const Vec3 &l, const Vec3 &eye, const Normal3 &n,
                    const Point3 &p) const;

    BuiltObjects objects_;
    std::vector<const Shape *> elements_;  // the aggregate's shapes: top-level unions split
    std::vector<uint8_t> masks_;           // their RayMask (POV-Ray's object flags)
    Aggregate aggregate_;
    Camera camera_;
    std::vector<LightDesc> lights_;
    RGB background_, ambientLight_;
    bool anyTransparent_ = false;  // some material lets light through: shadows look for it
    bool legacyOpacity_ = false;   // RenderSettings::legacyOpacity
    double workingGamma_ = 1;      // RenderSettings::workingGamma
    bool gammaOff_ = false;        // RenderSettings::gammaOff
    // A computed colour as the linear beauty image holds it (RenderSettings' gamma rule).
    RGB Displayed(const RGB &c) const {
        return gammaOff_ || workingGamma_ != 1 ? DisplayedDecoded(c) : c;
    }
    RGB DisplayedDecoded(const RGB &c) const;  // Displayed where a gamma applies
    // What a ray that hits nothing sees: the sky sphere's layers over the background.
    RGB Sky(const Ray &r) const;
    // `color` seen through the fogs over `depth` along r (POV-Ray's ComputeFog), for rays
    // outside every interior.
    RGB Fogged(const Ray &r, double depth, const RGB &color, const PathState &path) const;
    // The same through the rainbows (POV-Ray's ComputeRainbow), then the fogs.
    RGB Rainbowed(const Ray &r, double depth, const RGB &color, const PathState &path) const;
    RGB Atmosphere(const Ray &r, double depth, const RGB &color, const PathState &path) const {
        return Fogged(r, depth, Rainbowed(r, depth, color, path), path);
    }
    // A rainbow with its frame: the antisolar direction, up across it and right, the angles in
    // radians (its map's start, width, arc and falloff half-angles).
    struct Rainbow {
        RainbowDesc desc;
        Vec3 antisolar, up, right;
        double start = 0, width = 0, arc = 0, falloff = 0, falloffWidth = 0;
    };
    std::vector<Rainbow> rainbows_;
    bool atmosphere_ = false;  // fogs or rainbows
    std::optional<SkySphereDesc> sky_;
    std::vector<FogDesc> fogs_;
    int noiseGenerator_ = 2;
    RGB iridWavelength_;     // RenderSettings::iridWavelength
    double adcBailout_ = 0;  // RenderSettings::adcBailout
};

}  // namespace zs
