// zeroset: render implicit surfaces exactly; export to and compare with POV-Ray.
#include <pthread.h>

#include <csignal>
#include <cstdio>
#include <exception>
#include <string>

#include "cli/commands.h"
#include "core/leak_check.h"
#include "core/mutation.h"
#include "core/render/image_module.h"
#include "core/render/interrupt.h"

namespace {

// Only records the signal: the work polls it and unwinds, removing its temporary files. A second
// one stops the process at once, as without the handler (signal and raise are async-signal-safe).
void OnInterrupt(int signal) {
    if (zs::RequestInterrupt(signal)) return;
    std::signal(signal, SIG_DFL);
    std::raise(signal);
}

// SIGINT and SIGTERM stop the commands whose long work polls for them (render, compare, bench)
// cleanly. No SA_RESTART, so a blocking wait returns EINTR and can look at the flag. The other
// commands keep the default: stopped at once (their outputs are renamed into place when whole).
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

int Main(int argc, char **argv) {
    CLI::App app{
        "zeroset: an exact ray tracer for implicit surfaces, interoperating with POV-Ray 3.7"};
    app.require_subcommand(1);
    std::function<int()> run;
    zs::cli::AddRenderCommand(app, run);
    zs::cli::AddStitchCommand(app, run);
    zs::cli::AddExportCommand(app, run);
    zs::cli::AddCompareCommand(app, run);
    zs::cli::AddBenchCommand(app, run);
    zs::cli::AddImportCommand(app, run);
    zs::cli::AddCompareBlenderCommand(app, run);
    zs::cli::AddMeshCommand(app, run);
    zs::cli::AddCampaignCommand(app, run);
    zs::cli::SetCommandLine(argc, argv);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError &e) {
        return app.exit(e);
    }
    for (const char *polling : {"render", "compare", "bench", "campaign"})
        if (app.got_subcommand(polling)) InstallInterruptHandlers();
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

}  // namespace

// The passes over a scene recurse as deep as its nesting (import, build, export, intersection),
// bounded by the limits (csg_depth, sdl_nesting, the expression height): a few MB in an optimised
// build and several times that with the sanitizers' red zones, close to the default 8 MB stack.
// The command runs on a thread with a 512 MB stack (address space reserved, not memory used), so
// that the limits decide and not the stack. Interrupts are delivered to that thread (the main one
// blocks them), so that its blocking waits see EINTR.
int main(int argc, char **argv) {
    // A mutant asked for and not built (or misspelt) must not run the correct code unnoticed.
    if (const std::string bad = zs::mutation::CheckEnvironment(); !bad.empty()) {
        std::fprintf(stderr, "zeroset: error: %s\n", bad.c_str());
        return 2;
    }
    struct Call {
        int argc;
        char **argv;
        int rc = 1;
    } call{argc, argv};
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    pthread_attr_setstacksize(&attr, size_t(512) << 20);
    pthread_t command;
    auto body = [](void *p) -> void * {
        auto *c = static_cast<Call *>(p);
        c->rc = Main(c->argc, c->argv);
        return nullptr;
    };
    if (pthread_create(&command, &attr, body, &call) != 0) return Main(argc, argv);
    sigset_t interrupts;
    sigemptyset(&interrupts);
    sigaddset(&interrupts, SIGINT);
    sigaddset(&interrupts, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &interrupts, nullptr);
    pthread_join(command, nullptr);
    zs::WaitForImageModulePreload();
    zs::CheckLeaksNow();
    return zs::EndAfterLeakCheck(call.rc);
}
