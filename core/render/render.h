// The renderer: POV-Ray 3.7's classic Whitted model (ambient, diffuse with brilliance, phong,
// specular, reflection; point lights with hard shadows; trace.cpp), on tiles over a thread pool.
// Every pixel depends only on its own samples, so the image is identical for any thread count.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/math/stats.h"
#include "core/render/aggregate.h"
#include "core/render/camera.h"
#include "core/render/image_io.h"
#include "core/scene/build.h"
#include "core/scene/scene.h"

namespace zs {

struct RenderOptions {
    int width = 320, height = 240;
    int antialias = 1;        // n: an n x n grid of samples per pixel
    int maxDepth = 5;         // reflection depth limit (POV-Ray's max_trace_level)
    int threads = 0;          // 0: all cores
    bool progress = false;    // a progress bar on stderr
    bool geometry = false;    // also fill depth, normal and mask
};

// Geometry outputs. depth: distance from the camera location to the first hit (0 where nothing is
// hit), normal: unit normal facing the camera (0 where nothing is hit), mask: covered fraction.
struct RenderResult {
    Image beauty;             // linear RGB
    Image depth, normal, mask;
    Stats stats;
    double seconds = 0;
    int threads = 1;
};

// A scene ready to trace: shapes, materials, lights and camera.
class RenderScene {
  public:
    // runSolver: the solver for objects that name none. Throws SceneError.
    RenderScene(const SceneDesc &scene, const std::string &runSolver, int width, int height);

    RenderResult Render(const RenderOptions &options) const;

    // The beauty value of one pixel, exactly as Render() computes it (for arbitration).
    RGB RenderPixel(int x, int y, const RenderOptions &options) const;

    // One camera ray's first hit (for tests and arbitration); nullopt for a miss.
    std::optional<SurfaceInteraction> FirstHit(const Ray &r) const;
    const Camera &GetCamera() const { return camera_; }

  private:
    struct TraceContext {
        Stats &stats;
        int maxDepth;
    };
    std::optional<SurfaceInteraction> Trace(const Ray &r, Stats &stats) const;
    RGB Li(const Ray &r, int depth, TraceContext &ctx) const;
    RGB Shade(const Ray &r, const SurfaceInteraction &si, int depth,
              TraceContext &ctx) const;

    BuiltObjects objects_;
    Aggregate aggregate_;
    Camera camera_;
    std::vector<LightDesc> lights_;
    RGB background_, ambientLight_;
};

}  // namespace zs
