// Triangle mesh benchmarks: BVH build time, nearest-hit rays per second and bytes per triangle for
// tessellated spheres of about 10k, 100k and 1M triangles.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <random>
#include <vector>

#include "core/shapes/mesh.h"
#include "tests/shapes/mesh_test_util.h"

namespace zs {
namespace {

const Material kMat{};

// nLat bands, 2 nLat segments: 4 nLat (nLat - 1) triangles.
std::shared_ptr<const MeshData> SphereData(int nLat) {
    static std::map<int, std::shared_ptr<const MeshData>> cache;
    auto &d = cache[nLat];
    if (!d) d = test::UvSphere(1, nLat, 2 * nLat);
    return d;
}

void SetMeshCounters(benchmark::State &state, const Mesh &mesh) {
    state.counters["triangles"] = mesh.TriangleCount();
    state.counters["bytes_per_tri"] =
        static_cast<double>(mesh.MemoryBytes()) / std::max(1, mesh.TriangleCount());
    state.counters["nodes"] = mesh.NodeCount();
}

void BM_MeshBuild(benchmark::State &state) {
    auto data = SphereData(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        Mesh mesh(Transform(), &kMat, data);
        benchmark::DoNotOptimize(mesh.NodeCount());
        state.PauseTiming();
        SetMeshCounters(state, mesh);
        state.ResumeTiming();
    }
}

// Rays from a sphere of radius 3 towards random points of the mesh's box (about 3/4 hit).
void BM_MeshRays(benchmark::State &state) {
    Mesh mesh(Transform(), &kMat, SphereData(static_cast<int>(state.range(0))));
    constexpr int kRays = 1 << 14;
    std::mt19937 rng(1);
    std::normal_distribution<double> g(0, 1);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Ray> rays;
    for (int i = 0; i < kRays; ++i) {
        Vec3 o(g(rng), g(rng), g(rng));
        o = Normalize(o) * 3.0;
        rays.push_back({o, Normalize(Point3(u(rng), u(rng), u(rng)) - o)});
    }
    int64_t hits = 0, n = 0;
    for (auto _ : state) {
        const Ray &r = rays[n++ & (kRays - 1)];
        std::optional<ShapeHit> h = mesh.Intersect(r, 0, kInf);
        hits += h.has_value();
        benchmark::DoNotOptimize(h);
    }
    state.SetItemsProcessed(n);
    state.counters["hit_fraction"] = static_cast<double>(hits) / std::max<int64_t>(1, n);
    SetMeshCounters(state, mesh);
}

BENCHMARK(BM_MeshBuild)->Arg(50)->Arg(158)->Arg(500)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MeshRays)->Arg(50)->Arg(158)->Arg(500);

}  // namespace
}  // namespace zs

BENCHMARK_MAIN();
