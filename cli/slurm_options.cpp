// The options every command that can run on Slurm shares, and how a submission is reported.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "cli/commands.h"

namespace zs::cli {

namespace {
std::vector<std::string> commandLine;
}

void SetCommandLine(int argc, char **argv) { commandLine.assign(argv, argv + argc); }
const std::vector<std::string> &CommandLine() { return commandLine; }

std::vector<std::string> ArgumentsWithout(const std::string &subcommand,
                                          const std::vector<std::string> &dropValued) {
    const std::vector<std::string> flags = {"--slurm", "--dry-run", "--missing-only"};
    std::vector<std::string> valued = {"--partition", "--time", "--max-parallel", "--sbatch-arg"};
    valued.insert(valued.end(), dropValued.begin(), dropValued.end());
    std::vector<std::string> out;
    size_t i = 1;
    while (i < commandLine.size() && commandLine[i] != subcommand) ++i;
    for (++i; i < commandLine.size(); ++i) {
        const std::string &w = commandLine[i];
        if (w == "--") {  // the rest are positional
            out.insert(out.end(), commandLine.begin() + long(i), commandLine.end());
            break;
        }
        if (std::find(flags.begin(), flags.end(), w) != flags.end()) continue;
        bool dropped = false;
        for (const std::string &v : valued) {
            if (w == v) {
                ++i;  // and its value
                dropped = true;
            } else if (w.rfind(v + "=", 0) == 0) {
                dropped = true;
            } else if (v.size() == 2 && v[1] != '-' && w.size() > 2 && w.rfind(v, 0) == 0) {
                dropped = true;  // "-oFILE"
            }
            if (dropped) break;
        }
        if (!dropped) out.push_back(w);
    }
    return out;
}

void AddSlurmOptions(CLI::App *cmd, SlurmArgs &s) {
    cmd->add_flag(
        "--slurm", s.slurm,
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
                    sub.afterScript.c_str(), sub.submitScript.c_str(), tasks,
                    tasks == 1 ? "" : "s");
        return 0;
    }
    std::string jobs;
    for (const std::string &j : sub.arrayJobs) jobs += (jobs.empty() ? "" : " ") + j;
    std::printf("submitted array job%s %s (%zu task%s%s)", sub.arrayJobs.size() > 1 ? "s" : "",
                jobs.c_str(), tasks, tasks == 1 ? "" : "s",
                o.maxParallel > 0
                    ? (", at most " + std::to_string(o.maxParallel) + " at once").c_str()
                    : "");
    if (!sub.afterJob.empty())
        std::printf(" and job %s (%s)", sub.afterJob.c_str(), afterWhat.c_str());
    std::printf("\nwatch: %s\nscripts and logs: %s\n", sub.watch.c_str(),
                std::filesystem::path(sub.arrayScript).parent_path().c_str());
    return 0;
}

}  // namespace zs::cli
