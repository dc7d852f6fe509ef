#include "system/slurm.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/statfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <unordered_set>

#include "system/atomic_file.h"

extern char **environ;

namespace zs {

namespace fs = std::filesystem;

namespace {

// File systems that only the machine itself sees.
bool IsNodeLocal(const std::string &path, std::string *type) {
    struct statfs s {};
    fs::path p = path;
    std::error_code ec;
    while (!p.empty() && !fs::exists(p, ec)) p = p.parent_path();  // an output not yet made
    if (p.empty() || statfs(p.c_str(), &s) != 0) return false;
    constexpr long kTmpfs = 0x01021994, kRamfs = 0x858458f6;
    if (long(s.f_type) == kTmpfs) *type = "tmpfs";
    else if (long(s.f_type) == kRamfs) *type = "ramfs";
    else return false;
    return true;
}

std::string ShortHost(std::string h) {
    if (size_t dot = h.find('.'); dot != std::string::npos) h.resize(dot);
    return h;
}

// "" when every path is where other nodes can see it, as far as this machine can tell: a path on
// tmpfs is fine only if the partition's nodes are all this machine.
std::string CheckShared(const SlurmJobSpec &spec, const SlurmOptions &o) {
    std::vector<std::string> local;
    for (const std::string &p : spec.shared) {
        std::string type;
        if (IsNodeLocal(p, &type)) local.push_back("'" + p + "' (" + type + ")");
    }
    if (local.empty() || o.dryRun) return "";
    std::vector<std::string> argv = {"sinfo", "-h", "-o", "%n"};
    if (!o.partition.empty()) argv.insert(argv.end(), {"-p", o.partition});
    CommandOutput nodes = RunCommand(argv);
    char self[256] = {};
    gethostname(self, sizeof self - 1);
    std::istringstream in(nodes.output);
    std::vector<std::string> others;
    for (std::string n; in >> n;)
        if (ShortHost(n) != ShortHost(self)) others.push_back(n);
    if (nodes.status == 0 && others.empty() && !nodes.output.empty()) return "";
    std::string list;
    for (const std::string &l : local) list += (list.empty() ? "" : ", ") + l;
    std::string where = others.empty()
                            ? std::string("the cluster's nodes")
                            : "node " + others.front() + (others.size() > 1 ? " and others" : "");
    return list + " is on a file system only this machine sees, but " + where +
           " must read and write it: put the executable, the inputs and the outputs on a "
           "shared file system (NFS, Lustre, ...) mounted at the same path on every node";
}

std::string Header(const std::string &jobName, const fs::path &log, const SlurmJobSpec &spec,
                   const SlurmOptions &o, bool array) {
    std::ostringstream s;
    s << "#!/bin/bash\n"
      << "#SBATCH --job-name=" << jobName << "\n"
      << "#SBATCH --output=" << log.string() << "\n"
      << "#SBATCH --chdir=" << spec.workDir << "\n"
      << "#SBATCH --ntasks=1\n"
      << "#SBATCH --cpus-per-task=" << (array ? std::max(1, o.cpusPerTask) : 1) << "\n";
    if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << "\n";
    if (!o.timeLimit.empty() && array) s << "#SBATCH --time=" << o.timeLimit << "\n";
    return s.str();
}

// Each task first checks, on its node, that the shared paths are there.
std::string SharedCheck(const SlurmJobSpec &spec) {
    std::ostringstream s;
    s << "# zeroset, its inputs and its outputs must be at the same path on every node (a shared\n"
         "# file system); a node that lacks one says so here instead of failing later.\n"
         "for f in";
    for (const std::string &p : spec.shared) s << " " << ShellQuote(p);
    s << "; do\n"
         "    if [ ! -e \"$f\" ]; then\n"
         "        echo \"zeroset: error: '$f' does not exist on node $(hostname): it must be on a "
         "file system every node mounts at the same path\" >&2\n"
         "        exit 2\n"
         "    fi\n"
         "done\n";
    return s.str();
}

// The cluster's MaxArraySize (`scontrol show config`), or Slurm's default 1001 when it cannot be
// asked (a dry run on a machine without Slurm).
int MaxArraySize() {
    CommandOutput cfg = RunCommand({"scontrol", "show", "config"});
    std::istringstream in(cfg.output);
    for (std::string line; cfg.status == 0 && std::getline(in, line);) {
        if (line.rfind("MaxArraySize", 0) != 0) continue;
        const size_t eq = line.find('=');
        const int v = eq == std::string::npos ? 0 : std::atoi(line.c_str() + eq + 1);
        if (v > 0) return v;
    }
    return 1001;
}

// The job id of `sbatch --parsable` ("123" or "123;cluster").
std::string ParsableJobId(const std::string &out) {
    std::string id = out.substr(0, out.find_first_of(";\n"));
    if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) return "";
    return id;
}

}  // namespace

std::string ShellQuote(const std::string &w) {
    if (!w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_-+=/.,:%@") == std::string::npos)
        return w;
    std::string q = "'";
    for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string ShellWords(const std::vector<std::string> &words) {
    std::string s;
    for (size_t i = 0; i < words.size(); ++i) s += (i ? " " : "") + ShellQuote(words[i]);
    return s;
}

std::string SlurmArraySpec(const std::vector<int> &indices, int maxParallel) {
    std::string s;
    for (size_t i = 0; i < indices.size();) {
        size_t j = i;
        while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
        s += (s.empty() ? "" : ",") + std::to_string(indices[i]);
        if (j > i) s += "-" + std::to_string(indices[j]);
        i = j + 1;
    }
    if (maxParallel > 0) s += "%" + std::to_string(maxParallel);
    return s;
}

std::string SelfExecutable() {
    std::error_code ec;
    fs::path p = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string() : p.string();
}

CommandOutput RunCommand(const std::vector<std::string> &args) {
    CommandOutput r;
    int pipeFd[2];
    if (pipe2(pipeFd, O_CLOEXEC) != 0) return r;
    std::vector<char *> argv;
    for (const std::string &a : args) argv.push_back(const_cast<char *>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, pipeFd[1], 1);
    posix_spawn_file_actions_adddup2(&actions, pipeFd[1], 2);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    pid_t pid = 0;
    const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(pipeFd[1]);
    if (rc != 0) {
        close(pipeFd[0]);
        r.status = 127;
        r.output = std::string(args[0]) + ": " + std::strerror(rc);
        return r;
    }
    char buf[4096];
    for (ssize_t n; (n = read(pipeFd[0], buf, sizeof buf)) != 0;) {
        if (n < 0) {
            if (errno == EINTR) continue;
            break;
        }
        r.output.append(buf, size_t(n));
    }
    close(pipeFd[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return r;
}

SlurmSubmission SubmitToSlurm(const SlurmJobSpec &given, const SlurmOptions &o) {
    // Each shared path once (a campaign names its scenes once per task), in the order given.
    SlurmJobSpec spec = given;
    spec.shared.clear();
    std::unordered_set<std::string> seen;
    for (const std::string &p : given.shared)
        if (seen.insert(p).second) spec.shared.push_back(p);
    SlurmSubmission sub;
    if (spec.indices.empty()) {
        sub.error = "nothing to submit";
        return sub;
    }
    if (std::string err = CheckShared(spec, o); !err.empty()) {
        sub.error = err;
        return sub;
    }
    const fs::path dir = spec.scriptDir;
    std::error_code ec;
    fs::create_directories(dir / "logs", ec);
    if (ec) {
        sub.error = "cannot create '" + (dir / "logs").string() + "': " + ec.message();
        return sub;
    }
    const std::string jobName = "zeroset-" + spec.name;
    sub.arrayScript = (dir / "array.sbatch").string();
    std::string array = Header(jobName, dir / "logs" / "task-%A_%a.out", spec, o, true) +
                        "# One array task per task; the array's indices are given to sbatch. The\n"
                        "# task is the index plus the array's base (arrays past MaxArraySize).\n"
                        "set -u\nTASK=$(( ${ZEROSET_TASK_BASE:-0} + SLURM_ARRAY_TASK_ID ))\n" +
                        SharedCheck(spec) + "exec " + spec.taskCommand + "\n";
    if (std::string err = WriteFileAtomically(sub.arrayScript, array, true); !err.empty()) {
        sub.error = err;
        return sub;
    }
    const std::string dependency = spec.afterOk ? "afterok" : "afterany";
    if (!spec.afterCommand.empty()) {
        sub.afterScript = (dir / (spec.afterName + ".sbatch")).string();
        std::string after = Header(jobName + "-" + spec.afterName,
                                   dir / "logs" / (spec.afterName + "-%j.out"), spec, o, false) +
                            "# Runs after the array (" + dependency + ").\nset -u\n" +
                            SharedCheck(spec) + "exec " + spec.afterCommand + "\n";
        if (std::string err = WriteFileAtomically(sub.afterScript, after, true); !err.empty()) {
            sub.error = err;
            return sub;
        }
    }
    // Array indices must stay below the cluster's MaxArraySize (1001 unless its administrator set
    // another): larger task numbers go in further arrays of offsets from a base, which each
    // array task adds back ($TASK in the script), one array per block of MaxArraySize tasks.
    const int maxArray = MaxArraySize();
    struct Chunk {
        int base;
        std::vector<int> offsets;
    };
    std::vector<Chunk> chunks;
    for (int i : spec.indices) {
        const int base = i / maxArray * maxArray;
        if (chunks.empty() || chunks.back().base != base) chunks.push_back({base, {}});
        chunks.back().offsets.push_back(i - base);
    }
    // With a throttle, each array waits for the one before it (afterany), so that at most N tasks
    // run at once over all of them.
    auto arrayArgs = [&](const Chunk &ch, const std::string &previous) {
        std::vector<std::string> a = {"sbatch", "--parsable",
                                      "--array=" + SlurmArraySpec(ch.offsets, o.maxParallel)};
        if (ch.base > 0) {
            a.push_back("--export=ALL,ZEROSET_TASK_BASE=" + std::to_string(ch.base));
            a.push_back("--output=" + (dir / "logs").string() + "/task-%A_" +
                        std::to_string(ch.base) + "+%a.out");
        }
        if (!previous.empty()) a.push_back("--dependency=afterany:" + previous);
        a.insert(a.end(), o.sbatchArgs.begin(), o.sbatchArgs.end());
        a.push_back(sub.arrayScript);
        return a;
    };
    auto afterArgs = [&](const std::string &jobs) {
        std::vector<std::string> a = {"sbatch", "--parsable",
                                      "--dependency=" + dependency + ":" + jobs};
        // afterok: a failed task can never satisfy it; without this the step would stay pending.
        if (spec.afterOk) a.push_back("--kill-on-invalid-dep=yes");
        a.insert(a.end(), o.sbatchArgs.begin(), o.sbatchArgs.end());
        a.push_back(sub.afterScript);
        return a;
    };
    const bool chained = o.maxParallel > 0;

    // The submission itself, as a script too: what a dry run leaves for the user.
    sub.submitScript = (dir / "submit.sh").string();
    std::string submit = "#!/bin/bash\n# Submits the array" +
                         std::string(chunks.size() > 1 ? "s" : "") +
                         ", then the step after it.\nset -euo pipefail\n";
    std::string jobsVar;
    for (size_t k = 0; k < chunks.size(); ++k) {
        std::string cmd = ShellWords(arrayArgs(chunks[k], chained && k > 0 ? "PREV" : ""));
        if (size_t at = cmd.find("afterany:PREV"); at != std::string::npos)
            cmd.replace(at, 13, "afterany:${array" + std::to_string(k - 1) + "%%;*}");
        submit += "array" + std::to_string(k) + "=$(" + cmd + ")\n";
        jobsVar += (k ? ":" : "") + std::string("${array") + std::to_string(k) + "%%;*}";
    }
    if (!spec.afterCommand.empty()) {
        std::string after = ShellWords(afterArgs("JOBS"));
        after.replace(after.find(":JOBS"), 5, ":" + jobsVar);
        submit += "after=$(" + after + ")\necho \"array jobs " + jobsVar + ", " + spec.afterName +
                  " job ${after%%;*}\"\n";
    } else {
        submit += "echo \"array jobs " + jobsVar + "\"\n";
    }
    if (std::string err = WriteFileAtomically(sub.submitScript, submit, true); !err.empty()) {
        sub.error = err;
        return sub;
    }
    if (o.dryRun) return sub;

    std::string jobs;
    for (const Chunk &ch : chunks) {
        CommandOutput a = RunCommand(
            arrayArgs(ch, chained && !sub.arrayJobs.empty() ? sub.arrayJobs.back() : ""));
        if (a.status == 127) {
            sub.error = "sbatch was not found on PATH: zeroset submits through Slurm's own "
                        "commands, so run it on a Slurm submit host (or use --dry-run to write the "
                        "scripts only)";
            return sub;
        }
        const std::string id = a.status == 0 ? ParsableJobId(a.output) : "";
        if (id.empty()) {
            sub.error = (sub.arrayJobs.empty() ? std::string()
                                               : "array jobs " + jobs + " were submitted, but ") +
                        "sbatch refused the array (exit " + std::to_string(a.status) + "): " +
                        a.output;
            return sub;
        }
        sub.arrayJobs.push_back(id);
        jobs += (jobs.empty() ? "" : ",") + id;
    }
    sub.watch = "squeue -j " + jobs;
    if (!spec.afterCommand.empty()) {
        std::string deps;
        for (const std::string &j : sub.arrayJobs) deps += (deps.empty() ? "" : ":") + j;
        CommandOutput b = RunCommand(afterArgs(deps));
        sub.afterJob = b.status == 0 ? ParsableJobId(b.output) : "";
        if (sub.afterJob.empty()) {
            sub.error = "the array is job " + jobs + ", but sbatch refused the " + spec.afterName +
                        " step (exit " + std::to_string(b.status) + "): " + b.output;
            return sub;
        }
        sub.watch += "," + sub.afterJob;
    }
    return sub;
}

}  // namespace zs
