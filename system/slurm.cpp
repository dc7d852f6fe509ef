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
    if (long(s.f_type) == kTmpfs)
        *type = "tmpfs";
    else if (long(s.f_type) == kRamfs)
        *type = "ramfs";
    else
        return false;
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

namespace {

// One submission in its phases: the job scripts, the submission written as a script (what a dry
// run leaves for the user), then the sbatch calls. Each phase leaves its error in sub.error.
class Submitter {
  public:
    Submitter(const SlurmJobSpec &spec, const SlurmOptions &o, SlurmSubmission &sub)
        : spec_(spec),
          o_(o),
          sub_(sub),
          dir_(spec.scriptDir),
          jobName_("zeroset-" + spec.name),
          dependency_(spec.afterOk ? "afterok" : "afterany") {
        // Array indices must stay below the cluster's MaxArraySize (1001 unless its
        // administrator set another): larger task numbers go in further arrays of offsets from
        // a base, which each array task adds back ($TASK in the script), one array per block of
        // MaxArraySize tasks.
        const int maxArray = MaxArraySize();
        for (int i : spec.indices) {
            const int base = i / maxArray * maxArray;
            if (chunks_.empty() || chunks_.back().base != base) chunks_.push_back({base, {}});
            chunks_.back().offsets.push_back(i - base);
        }
    }

    bool WriteJobScripts() {
        std::error_code ec;
        fs::create_directories(dir_ / "logs", ec);
        if (ec) {
            sub_.error = "cannot create '" + (dir_ / "logs").string() + "': " + ec.message();
            return false;
        }
        sub_.arrayScript = (dir_ / "array.sbatch").string();
        std::string array =
            Header(jobName_, dir_ / "logs" / "task-%A_%a.out", spec_, o_, true) +
            "# One array task per task; the array's indices are given to sbatch. The\n"
            "# task is the index plus the array's base (arrays past MaxArraySize).\n"
            "set -u\nTASK=$(( ${ZEROSET_TASK_BASE:-0} + SLURM_ARRAY_TASK_ID ))\n" +
            SharedCheck(spec_) + "exec " + spec_.taskCommand + "\n";
        if (!Write(sub_.arrayScript, array)) return false;
        if (spec_.afterCommand.empty()) return true;
        sub_.afterScript = (dir_ / (spec_.afterName + ".sbatch")).string();
        std::string after =
            Header(jobName_ + "-" + spec_.afterName, dir_ / "logs" / (spec_.afterName + "-%j.out"),
                   spec_, o_, false) +
            "# Runs after the array (" + dependency_ + ").\nset -u\n" + SharedCheck(spec_) +
            "exec " + spec_.afterCommand + "\n";
        return Write(sub_.afterScript, after);
    }

    bool WriteSubmitScript() {
        sub_.submitScript = (dir_ / "submit.sh").string();
        std::string submit = "#!/bin/bash\n# Submits the array" +
                             std::string(chunks_.size() > 1 ? "s" : "") +
                             ", then the step after it.\nset -euo pipefail\n";
        std::string jobsVar;
        for (size_t k = 0; k < chunks_.size(); ++k) {
            std::string cmd = ShellWords(ArrayArgs(chunks_[k], Chained() && k > 0 ? "PREV" : ""));
            if (size_t at = cmd.find("afterany:PREV"); at != std::string::npos)
                cmd.replace(at, 13, "afterany:${array" + std::to_string(k - 1) + "%%;*}");
            submit += "array" + std::to_string(k) + "=$(" + cmd + ")\n";
            jobsVar += (k ? ":" : "") + std::string("${array") + std::to_string(k) + "%%;*}";
        }
        if (!spec_.afterCommand.empty()) {
            std::string after = ShellWords(AfterArgs("JOBS"));
            after.replace(after.find(":JOBS"), 5, ":" + jobsVar);
            submit += "after=$(" + after + ")\necho \"array jobs " + jobsVar + ", " +
                      spec_.afterName + " job ${after%%;*}\"\n";
        } else {
            submit += "echo \"array jobs " + jobsVar + "\"\n";
        }
        return Write(sub_.submitScript, submit);
    }

    void Submit() {
        std::string jobs;
        for (const Chunk &ch : chunks_) {
            CommandOutput a = RunCommand(
                ArrayArgs(ch, Chained() && !sub_.arrayJobs.empty() ? sub_.arrayJobs.back() : ""));
            if (a.status == 127) {
                sub_.error =
                    "sbatch was not found on PATH: zeroset submits through Slurm's own "
                    "commands, so run it on a Slurm submit host (or use --dry-run to write the "
                    "scripts only)";
                return;
            }
            const std::string id = a.status == 0 ? ParsableJobId(a.output) : "";
            if (id.empty()) {
                sub_.error =
                    (sub_.arrayJobs.empty() ? std::string()
                                            : "array jobs " + jobs + " were submitted, but ") +
                    "sbatch refused the array (exit " + std::to_string(a.status) + "): " + a.output;
                return;
            }
            sub_.arrayJobs.push_back(id);
            jobs += (jobs.empty() ? "" : ",") + id;
        }
        sub_.watch = "squeue -j " + jobs;
        if (spec_.afterCommand.empty()) return;
        std::string deps;
        for (const std::string &j : sub_.arrayJobs) deps += (deps.empty() ? "" : ":") + j;
        CommandOutput b = RunCommand(AfterArgs(deps));
        sub_.afterJob = b.status == 0 ? ParsableJobId(b.output) : "";
        if (sub_.afterJob.empty()) {
            sub_.error = "the array is job " + jobs + ", but sbatch refused the " +
                         spec_.afterName + " step (exit " + std::to_string(b.status) +
                         "): " + b.output;
            return;
        }
        sub_.watch += "," + sub_.afterJob;
    }

  private:
    struct Chunk {
        int base;
        std::vector<int> offsets;
    };

    bool Write(const std::string &path, const std::string &text) {
        sub_.error = WriteFileAtomically(path, text, true);
        return sub_.error.empty();
    }

    // With a throttle, each array waits for the one before it (afterany), so that at most N
    // tasks run at once over all of them.
    bool Chained() const { return o_.maxParallel > 0; }

    std::vector<std::string> ArrayArgs(const Chunk &ch, const std::string &previous) const {
        std::vector<std::string> a = {"sbatch", "--parsable",
                                      "--array=" + SlurmArraySpec(ch.offsets, o_.maxParallel)};
        if (ch.base > 0) {
            a.push_back("--export=ALL,ZEROSET_TASK_BASE=" + std::to_string(ch.base));
            a.push_back("--output=" + (dir_ / "logs").string() + "/task-%A_" +
                        std::to_string(ch.base) + "+%a.out");
        }
        if (!previous.empty()) a.push_back("--dependency=afterany:" + previous);
        a.insert(a.end(), o_.sbatchArgs.begin(), o_.sbatchArgs.end());
        a.push_back(sub_.arrayScript);
        return a;
    }

    std::vector<std::string> AfterArgs(const std::string &jobs) const {
        std::vector<std::string> a = {"sbatch", "--parsable",
                                      "--dependency=" + dependency_ + ":" + jobs};
        // afterok: a failed task can never satisfy it; without this the step would stay pending.
        if (spec_.afterOk) a.push_back("--kill-on-invalid-dep=yes");
        a.insert(a.end(), o_.sbatchArgs.begin(), o_.sbatchArgs.end());
        a.push_back(sub_.afterScript);
        return a;
    }

    const SlurmJobSpec &spec_;
    const SlurmOptions &o_;
    SlurmSubmission &sub_;
    const fs::path dir_;
    const std::string jobName_, dependency_;
    std::vector<Chunk> chunks_;
};

}  // namespace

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
    Submitter submitter(spec, o, sub);
    if (!submitter.WriteJobScripts() || !submitter.WriteSubmitScript() || o.dryRun) return sub;
    submitter.Submit();
    return sub;
}

}  // namespace zs
