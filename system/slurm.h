// Running independent tasks (campaign tasks, animation frames, tiles of one frame) on Slurm: an
// sbatch job array, one array task per task and at most N at once, and one dependent step (the
// campaign summary, the stitch) after it. zeroset talks to Slurm only through its commands
// (sbatch to submit; sinfo and scontrol to check the cluster) and writes the scripts it submits,
// so a user can read them, or submit them by hand after --dry-run.
#pragma once

#include <string>
#include <vector>

namespace zs {

struct SlurmOptions {
    std::string partition;                // --partition (default: the cluster's)
    std::string timeLimit;                // --time of each array task (default: the partition's)
    int maxParallel = 0;                  // %N: at most N array tasks at once (0: no limit)
    int cpusPerTask = 1;                  // --cpus-per-task: the threads a task uses
    std::vector<std::string> sbatchArgs;  // passed to both sbatch calls as they are
    bool dryRun = false;                  // write the scripts, do not submit
};

struct SlurmJobSpec {
    std::string name;          // the job name ("zeroset-" is prepended)
    std::string scriptDir;     // the scripts and the logs (logs/) go here; absolute
    std::string workDir;       // the tasks' working folder (--chdir); absolute
    std::vector<int> indices;  // array task ids, ascending
    // One array task: a shell command that reads $TASK, the task's number (one of `indices`).
    std::string taskCommand;
    // Paths every node must see at the same place (the executable, the inputs, the output
    // folder): checked before submitting where this machine can tell, and by each task on its
    // node, which fails with a message naming the node otherwise.
    std::vector<std::string> shared;
    std::string afterCommand;  // the dependent step; empty: none
    bool afterOk = false;      // afterok (it needs every task; cancelled if one fails) or afterany
    std::string afterName = "summary";
};

struct SlurmSubmission {
    std::string error;  // empty: written (and submitted unless a dry run)
    std::string arrayScript, afterScript, submitScript;  // submit.sh: the same sbatch commands
    // Job ids (none in a dry run): one array per block of the cluster's MaxArraySize tasks.
    std::vector<std::string> arrayJobs;
    std::string afterJob;
    std::string watch;  // a command that shows the jobs
};

SlurmSubmission SubmitToSlurm(const SlurmJobSpec &spec, const SlurmOptions &options);

// "0-3,5,7-9" (plus "%N" when maxParallel > 0): Slurm's --array syntax for the indices.
std::string SlurmArraySpec(const std::vector<int> &indices, int maxParallel);

// A word for a POSIX shell, single-quoted when it needs to be.
std::string ShellQuote(const std::string &word);
// Words for a POSIX shell, each quoted so, separated by spaces.
std::string ShellWords(const std::vector<std::string> &words);

// The absolute path of the running executable.
std::string SelfExecutable();

// Runs a command (argv[0] searched on PATH); its standard output and error, and the exit status
// (127: not found).
struct CommandOutput {
    int status = -1;
    std::string output;
};
CommandOutput RunCommand(const std::vector<std::string> &argv);

}  // namespace zs
