// zeroset: render implicit surfaces exactly; export to and compare with POV-Ray.
#include <cstdio>
#include <exception>

#include "cli/commands.h"

int main(int argc, char **argv) {
    CLI::App app{"zeroset: an exact ray tracer for implicit surfaces, interoperating with POV-Ray 3.7"};
    app.require_subcommand(1);
    std::function<int()> run;
    zs::cli::AddRenderCommand(app, run);
    zs::cli::AddExportCommand(app, run);
    zs::cli::AddCompareCommand(app, run);
    zs::cli::AddBenchCommand(app, run);
    zs::cli::AddImportCommand(app, run);
    zs::cli::AddCompareBlenderCommand(app, run);
    zs::cli::AddMeshCommand(app, run);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError &e) {
        return app.exit(e);
    }
    try {
        return run();
    } catch (const zs::SceneError &e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "zeroset: error: %s\n", e.what());
        return 1;
    }
}
