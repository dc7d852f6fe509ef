// Validation campaigns: a YAML file names scenes (or globs), frames, sizes and solvers, and which
// of render / compare / bench to run on them; it expands into a fixed list of tasks. Each task
// writes one result file, so a campaign resumes where it stopped and a Slurm job array (one
// array task per campaign task, system/slurm.h) runs the same tasks as a local run. The
// summary (CSV and an HTML report) is made from the result files alone.
//
//   campaign: corpus                # a name (default: the file's stem)
//   output: corpus.out              # the results folder, relative to this file
//                                   # (default: <stem>.out)
//   tasks:
//     - kind: compare               # render | compare | bench
//       scenes: [scenes/tori.yaml, "scenes/metaballs_*.yaml"]   # relative to this file
//       sizes: [160x120]            # default: the scene's own size (compare: 160x120)
//       solvers: [auto, sturm]      # default: the scene's
//       frames: 0..3                # an animation's frames (time f / fps); default: a still
//       fps: 24
//       threads: 1                  # per task (default 1: tasks run side by side instead)
//       aa: 1                       # render only
//       include_paths: [...]        # .pov scenes: searched for #include (POV-Ray's +L)
//       skip_unsupported: false     # .pov scenes: leave out objects zeroset does not model
#pragma once

#include <string>
#include <vector>

#include "validate/compare.h"

namespace zs {

enum class TaskKind { Render, Compare, Bench };
const char *TaskKindName(TaskKind kind);

struct CampaignTask {
    int index = 0;   // its place in the campaign: the Slurm array index
    std::string id;  // unique, file-name safe: "compare-tori-160x120-auto-f0003"
    TaskKind kind = TaskKind::Render;
    std::string scene;      // absolute path
    std::string sceneName;  // as the campaign file wrote it (or the glob's match, relative)
    int frame = -1;         // -1: a still at time 0
    int firstFrame = 0, lastFrame = 0;
    double fps = 24;
    int width = 0, height = 0;  // 0: the scene's own
    std::string solver;         // empty: the scene's
    int threads = 1, antialias = 0;
    std::vector<std::string> includePaths;
    bool skipUnsupported = false;
};

struct Campaign {
    std::string file;  // the campaign file, absolute
    std::string name;
    std::string output;  // the results folder, absolute
    std::vector<CampaignTask> tasks;
    CompareThresholds thresholds;
};

// A fingerprint of the expanded task list (the ids in order): an array task checks it, so that a
// campaign file edited after its submission is refused instead of running other tasks.
std::string CampaignFingerprint(const Campaign &c);

// Reads and expands a campaign file; `output` (if not empty) replaces the file's output folder.
// Throws SceneError at file:line:column for anything malformed, for a glob that matches nothing
// and for a scene that does not exist.
Campaign LoadCampaign(const std::string &path, const std::string &output = "");

// Where a task's files go, all under the campaign's output folder.
std::string TaskResultPath(const Campaign &c, const CampaignTask &t);  // results/ID.json
std::string TaskFolder(const Campaign &c, const CampaignTask &t);      // tasks/ID/

// What one task produced, as its result file holds it.
// "pass" or "geometry-only".
inline bool TaskPassed(const std::string &status) {
    return status == "pass" || status == "geometry-only";
}

struct TaskResult {
    bool present = false;  // a result file exists (otherwise the task is missing)
    // "pass", "geometry-only" (a compare whose beauty was not counted), "fail" (a compare over its
    // thresholds), "error"
    std::string status;
    std::string message;                             // why it failed or could not run
    std::string node;                                // the host that ran it
    std::string slurmJob;                            // "ARRAYJOB_TASK" under Slurm, else empty
    std::string started;                             // UTC, ISO 8601
    double seconds = 0;                              // wall time of the whole task
    double zerosetSeconds = -1, povraySeconds = -1;  // trace times (compare, bench)
    std::string image;               // the zeroset image, relative to the output folder
    std::string report;              // compare: its HTML report, relative to the output folder
    std::vector<ImageCheck> checks;  // compare
    std::string detail;              // bench: the table rows; render: the statistics line
};

// Runs task `index` (skipped, returning its existing result, unless `rerun`), writes its result
// file atomically and returns the result. A task that cannot run gets an "error" result.
TaskResult RunCampaignTask(const Campaign &c, int index, bool quiet = false);

// The result of a task from its file (present = false when there is none or it is unreadable).
TaskResult ReadTaskResult(const Campaign &c, const CampaignTask &t);

// Indices of the tasks that have no result yet (and, with `failedToo`, those that failed).
std::vector<int> PendingTasks(const Campaign &c, bool failedToo = false);

struct CampaignSummary {
    int total = 0, passed = 0, failed = 0, errors = 0, missing = 0;
    int geometryOnly = 0;  // of the passed: compares whose beauty was not counted
    std::string csvPath, htmlPath;
};
// Writes summary.csv and report.html into the output folder from the result files.
CampaignSummary WriteCampaignSummary(const Campaign &c);

// Runs every pending task one after another, then writes the summary. Returns the exit status:
// 0 every task passed, 1 some failed or errored.
int RunCampaignLocally(const Campaign &c, bool rerunFailed, bool quiet);

}  // namespace zs
