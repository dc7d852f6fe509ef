// The options every command that can run on Slurm shares, and how a submission is reported.
#include <cstdio>

#include "cli/commands.h"

namespace zs::cli {

void AddSlurmOptions(CLI::App *cmd, SlurmArgs &s) {
    cmd->add_flag("--slurm", s.slurm,
                  "Submit to Slurm instead of running here: an sbatch job array (one array task per "
                  "task) and a step after it; prints the job ids and a command to watch them");
    cmd->add_option("--partition", s.options.partition, "--slurm: the partition (sbatch -p)");
    cmd->add_option("--time", s.options.timeLimit,
                    "--slurm: the time limit of each array task (sbatch --time, e.g. 10:00)");
    cmd->add_option("--max-parallel", s.options.maxParallel,
                    "--slurm: at most N array tasks at once (the array's %N; 0: no limit)")
        ->check(CLI::Range(0, 1000000));
    cmd->add_option("--sbatch-arg", s.options.sbatchArgs,
                    "--slurm: one more argument for sbatch, e.g. --sbatch-arg=--account=A; may be "
                    "repeated");
    cmd->add_flag("--dry-run", s.options.dryRun,
                  "--slurm: write the scripts (and submit.sh, the sbatch commands) without "
                  "submitting");
}

std::string SlurmArgs::Conflict() const {
    if (slurm) return "";
    if (!options.partition.empty()) return "--partition";
    if (!options.timeLimit.empty()) return "--time";
    if (options.maxParallel) return "--max-parallel";
    if (!options.sbatchArgs.empty()) return "--sbatch-arg";
    if (options.dryRun) return "--dry-run";
    return "";
}

int ReportSubmission(const SlurmSubmission &sub, const SlurmOptions &o, size_t tasks,
                     const std::string &afterWhat) {
    if (!sub.error.empty()) {
        std::fprintf(stderr, "zeroset: error: %s\n", sub.error.c_str());
        return 1;
    }
    if (o.dryRun) {
        std::printf("wrote %s%s%s and %s (not submitted: run it to submit %zu array task%s)\n",
                    sub.arrayScript.c_str(), sub.afterScript.empty() ? "" : ", ",
                    sub.afterScript.c_str(), sub.submitScript.c_str(), tasks, tasks == 1 ? "" : "s");
        return 0;
    }
    std::printf("submitted array job %s (%zu task%s%s)", sub.arrayJob.c_str(), tasks,
                tasks == 1 ? "" : "s",
                o.maxParallel > 0 ? (", at most " + std::to_string(o.maxParallel) + " at once").c_str()
                                  : "");
    if (!sub.afterJob.empty()) std::printf(" and job %s (%s)", sub.afterJob.c_str(), afterWhat.c_str());
    std::printf("\nwatch: %s\nscripts and logs: %s\n", sub.watch.c_str(),
                std::filesystem::path(sub.arrayScript).parent_path().c_str());
    return 0;
}

}  // namespace zs::cli
