// Parse time of POV-Ray scenes with their standard includes (shapes.inc, colors.inc,
// textures.inc: ~110 macros, ~120 functions and 77 textures), the whole import from file to
// validated scene model. Target: under 50 ms for a sample scene.
//   build/zeroset_parse_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <filesystem>

#include "importers/pov/pov_importer.h"

namespace {

const char *kScenes[] = {"objects/quartic/monkey.pov", "objects/blob.pov", "objects/wtorus.pov",
                         "advanced/pawns.pov"};

void BM_ImportPov(benchmark::State &state) {
    const std::string path =
        std::string("/usr/share/doc/povray/examples/") + kScenes[state.range(0)];
    if (!std::filesystem::exists(path)) {
        state.SkipWithError("povray-examples is not installed");
        return;
    }
    state.SetLabel(kScenes[state.range(0)]);
    zs::PovImportOptions opt;
    opt.debugOut = [](const std::string &) {};
    size_t objects = 0;
    for (auto _ : state) {
        zs::PovImportResult r = zs::LoadPovScene(path, opt);
        objects = r.scene.objects.size();
        benchmark::DoNotOptimize(objects);
    }
    state.counters["objects"] = double(objects);
}
BENCHMARK(BM_ImportPov)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
