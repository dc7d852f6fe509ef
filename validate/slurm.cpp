#include "validate/slurm.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/statfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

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
    std::string where = others.empty() ? std::string("the cluster's nodes")
                                       : "node " + others.front() + (others.size() > 1 ? " and others" : "");
    return list + " is on a file system only this machine sees, but " + where +
           " must read and write it: put the executable, the inputs and the outputs on a "
           "shared file system (NFS, Lustre, ...) mounted at the same path on every node";
}

std::string WriteScript(const fs::path &path, const std::string &text) {
    const fs::path tmp = path.string() + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        out.flush();
        if (!out) return "cannot write '" + tmp.string() + "'";
    }
    std::error_code ec;
    fs::permissions(tmp, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                    fs::perm_options::add, ec);
    fs::rename(tmp, path, ec);
    if (ec) return "cannot write '" + path.string() + "': " + ec.message();
    return "";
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

std::string JoinWords(const std::vector<std::string> &words) {
    std::string s;
    for (const std::string &w : words) s += (s.empty() ? "" : " ") + ShellQuote(w);
    return s;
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

SlurmSubmission SubmitToSlurm(const SlurmJobSpec &spec, const SlurmOptions &o) {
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
                        "# One array task per task; the array's indices are given to sbatch.\n"
                        "set -u\n" + SharedCheck(spec) + "exec " + spec.taskCommand + "\n";
    if (std::string err = WriteScript(sub.arrayScript, array); !err.empty()) {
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
        if (std::string err = WriteScript(sub.afterScript, after); !err.empty()) {
            sub.error = err;
            return sub;
        }
    }
    // The submission itself, as a script too: what a dry run leaves for the user.
    std::vector<std::string> arrayArgs = {"sbatch", "--parsable",
                                          "--array=" + SlurmArraySpec(spec.indices, o.maxParallel)};
    arrayArgs.insert(arrayArgs.end(), o.sbatchArgs.begin(), o.sbatchArgs.end());
    arrayArgs.push_back(sub.arrayScript);
    auto afterArgs = [&](const std::string &job) {
        std::vector<std::string> a = {"sbatch", "--parsable",
                                      "--dependency=" + dependency + ":" + job};
        // afterok: a failed task can never satisfy it; without this the step would stay pending.
        if (spec.afterOk) a.push_back("--kill-on-invalid-dep=yes");
        a.insert(a.end(), o.sbatchArgs.begin(), o.sbatchArgs.end());
        a.push_back(sub.afterScript);
        return a;
    };
    sub.submitScript = (dir / "submit.sh").string();
    std::string submit = "#!/bin/bash\n# Submits the array, then the step after it.\nset -euo pipefail\n"
                         "array=$(" + JoinWords(arrayArgs) + ")\n";
    if (!spec.afterCommand.empty()) {
        std::string after = JoinWords(afterArgs("JOB"));
        after.replace(after.find(":JOB"), 4, ":${array%%;*}");
        submit += "after=$(" + after + ")\necho \"array job ${array%%;*}, " + spec.afterName +
                  " job ${after%%;*}\"\n";
    } else {
        submit += "echo \"array job ${array%%;*}\"\n";
    }
    if (std::string err = WriteScript(sub.submitScript, submit); !err.empty()) {
        sub.error = err;
        return sub;
    }
    if (o.dryRun) return sub;

    CommandOutput a = RunCommand(arrayArgs);
    if (a.status == 127) {
        sub.error = "sbatch was not found on PATH: zeroset submits through Slurm's own commands, so "
                    "run it on a Slurm submit host (or use --dry-run to write the scripts only)";
        return sub;
    }
    sub.arrayJob = a.status == 0 ? ParsableJobId(a.output) : "";
    if (sub.arrayJob.empty()) {
        sub.error = "sbatch refused the array (exit " + std::to_string(a.status) + "): " + a.output;
        return sub;
    }
    sub.watch = "squeue -j " + sub.arrayJob;
    if (!spec.afterCommand.empty()) {
        CommandOutput b = RunCommand(afterArgs(sub.arrayJob));
        sub.afterJob = b.status == 0 ? ParsableJobId(b.output) : "";
        if (sub.afterJob.empty()) {
            sub.error = "the array is job " + sub.arrayJob + ", but sbatch refused the " +
                        spec.afterName + " step (exit " + std::to_string(b.status) + "): " + b.output;
            return sub;
        }
        sub.watch += "," + sub.afterJob;
    }
    return sub;
}

}  // namespace zs
