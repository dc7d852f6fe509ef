// zeroset: render implicit surfaces exactly; export to and compare with POV-Ray.
#include <csignal>
#include <cstdio>
#include <exception>

#include "cli/commands.h"
#include "core/render/interrupt.h"

namespace {

// Only records the signal: the work polls it and unwinds, removing its temporary files.
void OnInterrupt(int signal) { zs::RequestInterrupt(signal); }

// SIGINT and SIGTERM stop the command cleanly; a second one while it unwinds is ignored (the
// unwinding is short). No SA_RESTART, so a blocking wait returns EINTR and can look at the flag.
void InstallInterruptHandlers() {
    struct sigaction sa {};
    sa.sa_handler = OnInterrupt;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
}

int ExitInterrupted(int signal, const std::string &what) {
    std::fprintf(stderr, "zeroset: %s; no unfinished output was left\n", what.c_str());
    return 128 + signal;
}

// An interrupt after the last check (what was finished stays), or one that made the command fail
// some other way: the exit status says interrupted. 0 if there was none.
int LateInterrupt() {
    const int s = zs::InterruptSignal();
    return s ? ExitInterrupted(s, "interrupted by " + zs::SignalName(s)) : 0;
}

}  // namespace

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
    InstallInterruptHandlers();
    try {
        const int rc = run();
        if (int late = LateInterrupt()) return late;
        return rc;
    } catch (const zs::Interrupted &e) {
        return ExitInterrupted(e.Signal(), e.what());
    } catch (const zs::SceneError &e) {
        if (int late = LateInterrupt()) return late;
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    } catch (const std::exception &e) {
        if (int late = LateInterrupt()) return late;
        std::fprintf(stderr, "zeroset: error: %s\n", e.what());
        return 1;
    }
}
