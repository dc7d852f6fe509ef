// zeroset campaign FILE [-o OUT] [--list] [--task I] [--summary] [--rerun-failed] [-q]
//                       [--slurm [--partition P] [--time T] [--max-parallel N]
//                                [--sbatch-arg ARG]... [--dry-run]]
// The engine is validate/campaign.h; this parses flags and picks what to run.
#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "validate/campaign.h"

namespace zs::cli {

namespace {

struct CampaignArgs {
    std::string file, output;
    bool list = false, summary = false, rerunFailed = false, quiet = false;
    int task = -1;
    std::string fingerprint;  // --task from a Slurm array: the task list it was submitted with
    SlurmArgs slurm;
};

int SubmitCampaign(const CampaignArgs &a, const Campaign &c) {
    const std::vector<int> pending = PendingTasks(c, a.rerunFailed);
    if (pending.empty()) {
        CampaignSummary s = WriteCampaignSummary(c);
        std::printf("every one of the %zu tasks has a result: nothing to submit; %s\n",
                    c.tasks.size(), s.htmlPath.c_str());
        return s.passed == s.total ? 0 : 1;
    }
    const std::string exe = SelfExecutable();
    std::error_code ec;
    SlurmJobSpec spec;
    spec.name = c.name;
    spec.scriptDir = (std::filesystem::path(c.output) / "slurm").string();
    spec.workDir = std::filesystem::current_path(ec).string();
    spec.indices = pending;
    const std::string common =
        ShellQuote(exe) + " campaign " + ShellQuote(c.file) + " -o " + ShellQuote(c.output);
    spec.taskCommand = common + " --task \"$TASK\" --fingerprint " + CampaignFingerprint(c);
    spec.afterCommand = common + " --summary";
    spec.afterOk = false;  // the summary reports the tasks that failed or never ran
    spec.shared = {exe, c.file, c.output};
    for (const CampaignTask &t : c.tasks) spec.shared.push_back(t.scene);
    // One CPU per thread of the busiest task (a task's threads: 0 means all of the node's).
    int cpus = 1;
    for (const CampaignTask &t : c.tasks) cpus = std::max(cpus, t.threads);
    SlurmOptions o = a.slurm.options;
    o.cpusPerTask = cpus;
    std::filesystem::create_directories(c.output, ec);
    SlurmSubmission sub = SubmitToSlurm(spec, o);
    int rc = ReportSubmission(sub, o, pending.size(), "the summary, after any");
    if (rc == 0 && !o.dryRun)
        std::printf("report: %s (written when job %s ends)\n",
                    (std::filesystem::path(c.output) / "report.html").c_str(),
                    sub.afterJob.c_str());
    return rc;
}

int RunCampaign(const CampaignArgs &a) {
    if (std::string flag = a.slurm.Conflict(); !flag.empty()) {
        std::fprintf(stderr, "zeroset: error: %s goes with --slurm\n", flag.c_str());
        return 1;
    }
    const int modes =
        (a.list ? 1 : 0) + (a.summary ? 1 : 0) + (a.task >= 0 ? 1 : 0) + (a.slurm.slurm ? 1 : 0);
    if (modes > 1) {
        std::fprintf(stderr,
                     "zeroset: error: give at most one of --list, --task, --summary and "
                     "--slurm\n");
        return 1;
    }
    const Campaign c = LoadCampaign(a.file, a.output);  // throws SceneError, located
    if (a.list) {
        for (const CampaignTask &t : c.tasks) {
            TaskResult r = ReadTaskResult(c, t);
            std::printf("%d\t%s\t%s\n", t.index, t.id.c_str(),
                        r.present ? r.status.c_str() : "missing");
        }
        return 0;
    }
    if (a.summary) {
        CampaignSummary s = WriteCampaignSummary(c);
        std::printf(
            "%d tasks: %d passed (%d on geometry only), %d failed, %d errors, %d missing\n%s\n%s\n",
            s.total, s.passed, s.geometryOnly, s.failed, s.errors, s.missing, s.htmlPath.c_str(),
            s.csvPath.c_str());
        return s.passed == s.total ? 0 : 1;
    }
    if (!a.fingerprint.empty() && a.fingerprint != CampaignFingerprint(c)) {
        std::fprintf(stderr,
                     "zeroset: error: %s expands to other tasks than when it was submitted (task "
                     "list %s, now %s): the file or its globs changed; submit it again\n",
                     a.file.c_str(), a.fingerprint.c_str(), CampaignFingerprint(c).c_str());
        return 1;
    }
    if (a.task >= 0) {
        TaskResult r = RunCampaignTask(c, a.task, a.quiet);
        return r.status == "pass" ? 0 : 1;
    }
    if (a.slurm.slurm) return SubmitCampaign(a, c);
    return RunCampaignLocally(c, a.rerunFailed, a.quiet);
}

}  // namespace

void AddCampaignCommand(CLI::App &app, std::function<int()> &run) {
    auto args = std::make_shared<CampaignArgs>();
    CLI::App *cmd = app.add_subcommand(
        "campaign",
        "Run a validation campaign (a YAML file of render / compare / bench tasks over scenes, "
        "frames, sizes and solvers): each task writes one result file, tasks that have one are "
        "skipped, and summary.csv and report.html list them all. Locally one task after another, "
        "or on Slurm as a job array (--slurm).\nExit status: 0 every task passed, 1 not");
    cmd->add_option("file", args->file, "The campaign file (.yaml; docs/commands.md, campaign)")
        ->required();
    cmd->add_option("-o,--output", args->output,
                    "The results folder (default: the file's 'output', else <file stem>.out beside "
                    "it)");
    cmd->add_flag("--list", args->list, "Print the tasks (index, id, result) and stop");
    cmd->add_option("--task", args->task,
                    "Run task I only (0-based), even if it has a result: what each Slurm array "
                    "task runs")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--fingerprint", args->fingerprint,
                    "With --task: refuse to run unless the campaign still expands to the task list "
                    "of this fingerprint (the Slurm array passes the one it was submitted with)");
    cmd->add_flag("--summary", args->summary,
                  "Only write summary.csv and report.html from the results there are: the step "
                  "after a Slurm array");
    cmd->add_flag("--rerun-failed", args->rerunFailed,
                  "Also run again the tasks whose result is a failure or an error");
    cmd->add_flag("-q,--quiet", args->quiet, "No progress lines");
    AddSlurmOptions(cmd, args->slurm);
    cmd->callback([&run, args]() { run = [args]() { return RunCampaign(*args); }; });
}

}  // namespace zs::cli
