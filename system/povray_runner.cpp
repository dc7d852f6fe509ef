// Runs povray with posix_spawnp (no shell) and parses its statistics. Option meanings from
// POV-Ray 3.7's documentation and backend/render/tracetask.cpp (antialiasing).
#include "system/povray_runner.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <vector>

#include "core/render/interrupt.h"

extern char **environ;

namespace zs {

namespace {

namespace fs = std::filesystem;

std::string Fmt(double v) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.6g", v);
    return buf;
}

// Reads both pipes to their ends without letting either fill up and block povray. Returns false,
// the pipes closed, as soon as an interrupt is requested or the deadline (if any) passes: polled
// every 50 ms, since the signal may be delivered to another thread and never interrupt this poll.
bool Drain(int outFd, int errFd, std::string *out, std::string *err,
           std::optional<std::chrono::steady_clock::time_point> deadline) {
    pollfd fds[2] = {{outFd, POLLIN, 0}, {errFd, POLLIN, 0}};
    std::string *dst[2] = {out, err};
    int open = 2;
    char buf[65536];
    while (open > 0) {
        if (InterruptSignal() || (deadline && std::chrono::steady_clock::now() > *deadline)) {
            for (pollfd &f : fds)
                if (f.fd >= 0) close(f.fd);
            return false;
        }
        if (poll(fds, 2, 50) < 0) {
            if (errno == EINTR) continue;
            break;
        }
        for (int i = 0; i < 2; ++i) {
            if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
            ssize_t n = read(fds[i].fd, buf, sizeof(buf));
            if (n > 0) {
                dst[i]->append(buf, size_t(n));
            } else if (n == 0 || errno != EINTR) {
                close(fds[i].fd);
                fds[i].fd = -1;
                --open;
            }
        }
    }
    for (pollfd &f : fds)
        if (f.fd >= 0) close(f.fd);
    return true;
}

int Reap(pid_t pid) {
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return status;
}

// After an interrupt: povray gets the same signal (it stops its render threads and exits), and
// SIGKILL if it is still running a second later; either way it is reaped.
void StopChild(pid_t pid, int signal) {
    kill(pid, signal);
    for (int i = 0; i < 100; ++i) {
        int status = 0;
        const pid_t r = waitpid(pid, &status, WNOHANG);
        if (r == pid || (r < 0 && errno != EINTR)) return;
        usleep(10000);
    }
    kill(pid, SIGKILL);
    Reap(pid);
}

// POV-Ray's most useful line: the parser's "Parse Error: ...", "... error", or an uncaught
// exception's "what(): ..."; "" if there is none.
std::string ErrorLine(const std::string &output) {
    std::istringstream in(output);
    for (std::string l; std::getline(in, l);) {
        if (l.find("Error") == std::string::npos && l.find("error") == std::string::npos &&
            l.find("what():") == std::string::npos)
            continue;
        // Trimmed, runs of blanks made one ("what():  Cannot access data in file.").
        std::string line;
        for (char c : l) {
            if (c == '\t' || c == '\r') c = ' ';
            if (c != ' ' || (!line.empty() && line.back() != ' ')) line += c;
        }
        while (!line.empty() && line.back() == ' ') line.pop_back();
        return line;
    }
    return "";
}

// The last `n` non-blank lines of POV-Ray's output, trimmed and joined by " | ".
std::string LastLines(const std::string &output, int n) {
    std::vector<std::string> lines;
    std::istringstream in(output);
    for (std::string l; std::getline(in, l);) {
        while (!l.empty() && (l.back() == ' ' || l.back() == '\r' || l.back() == '\t'))
            l.pop_back();
        const size_t start = l.find_first_not_of(" \t");
        if (start != std::string::npos) lines.push_back(l.substr(start));
    }
    std::string out;
    for (size_t i = lines.size() > size_t(n) ? lines.size() - size_t(n) : 0; i < lines.size(); ++i)
        out += (out.empty() ? "" : " | ") + lines[i];
    return out;
}

// Why `path` is not a whole PNG, or "": it must start with the PNG signature and end with the
// IEND chunk. POV-Ray can exit 0 having written a cut-off file (a full disk).
std::string PngProblem(const fs::path &path) {
    static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    std::ifstream f(path, std::ios::binary);
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    char head[8] = {}, tail[12] = {};
    if (!f || ec) return "its image cannot be read back";
    if (size < sizeof head + sizeof tail)
        return "its image is truncated (" + std::to_string(size) + " bytes)";
    f.read(head, sizeof head);
    f.seekg(-std::streamoff(sizeof tail), std::ios::end);
    f.read(tail, sizeof tail);
    if (!f) return "its image cannot be read back";
    if (std::memcmp(head, kSignature, sizeof head) != 0) return "its image is not a PNG file";
    if (std::memcmp(tail + 4, "IEND", 4) != 0)
        return "its image is truncated (" + std::to_string(size) + " bytes, no PNG end chunk)";
    return "";
}

// Moves the finished image to `out` whole: a rename, or across file systems a copy to a
// temporary name beside `out` renamed when complete. Returns "" or the error.
std::string MoveImage(const fs::path &from, const fs::path &out) {
    std::error_code ec;
    fs::rename(from, out, ec);
    if (!ec) return "";
    const fs::path part = out.parent_path() / (".zeroset-tmp-" + out.filename().string());
    ec.clear();
    fs::copy_file(from, part, fs::copy_options::overwrite_existing, ec);
    if (!ec) fs::rename(part, out, ec);
    if (!ec) return "";
    std::error_code ignored;
    fs::remove(part, ignored);
    return "cannot move the image to " + out.string() + ": " + ec.message();
}

// "0 hours  0 minutes  1 seconds (1.234 seconds)" -> 1.234
double SecondsIn(const std::string &line) {
    static const std::regex kSeconds(R"(\(([0-9.]+) seconds\))");
    std::smatch m;
    if (std::regex_search(line, m, kSeconds)) return std::stod(m[1]);
    return -1;
}

bool SafeName(const std::string &name) {
    for (char c : name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-' ||
              c == '+'))
            return false;
    return !name.empty() && name[0] != '-' && name[0] != '+';
}

std::atomic<int> counter{0};

}  // namespace

void ParsePovrayOutput(const std::string &text, PovRunResult *result) {
    std::vector<std::string> lines;
    {
        std::istringstream in(text);
        std::string l;
        while (std::getline(in, l)) {
            if (!l.empty() && l.back() == '\r') l.pop_back();
            lines.push_back(l);
        }
    }
    static const std::regex kThreads(R"(using ([0-9]+) thread\(s\) with ([0-9.]+) CPU-seconds)");
    static const std::regex kPixelStats(R"(^Pixels:\s+([0-9]+)\s+Samples:\s+([0-9]+))");
    auto startsWith = [](const std::string &s, const char *p) { return s.rfind(p, 0) == 0; };
    for (size_t i = 0; i < lines.size(); ++i) {
        const std::string &l = lines[i];
        // "File 'x.pov' line 4: Parse Warning: ...", "Warning: ...", but not the option dump's
        // "Warning Stream to console".
        if (l.find("Warning:") != std::string::npos) {
            std::string w = l;
            // Multi-line warnings (isosurface gradients) continue on indented/plain lines.
            while (i + 1 < lines.size() && !lines[i + 1].empty() &&
                   lines[i + 1].find("Warning:") == std::string::npos &&
                   !startsWith(lines[i + 1], "File ") && !startsWith(lines[i + 1], "---") &&
                   !startsWith(lines[i + 1], "===") && !startsWith(lines[i + 1], "Parse") &&
                   !startsWith(lines[i + 1], "Render") && !startsWith(lines[i + 1], "  ")) {
                w += " " + lines[++i];
            }
            result->warnings.push_back(w);
            continue;
        }
        // "Pixels:  81760   Samples:  111132   Smpls/Pxl: 1.36"
        if (std::smatch m; std::regex_search(l, m, kPixelStats)) {
            result->pixelsTraced = std::stoll(m[1]);
            result->samplesAdded = std::stoll(m[2]);
            continue;
        }
        const bool parse = l.find("Parse Time:") != std::string::npos;
        const bool trace = l.find("Trace Time:") != std::string::npos;
        if (!parse && !trace) continue;
        const double s = SecondsIn(l);
        if (parse) result->parseSeconds = s;
        if (trace) {
            result->traceSeconds = s;
            std::smatch m;
            if (i + 1 < lines.size() && std::regex_search(lines[i + 1], m, kThreads)) {
                result->traceThreads = std::stoi(m[1]);
                result->traceCpuSeconds = std::stod(m[2]);
            }
        }
    }
}

namespace {

// The scene as POV-Ray is given it. Its own option parser splits on spaces and treats ';' as a
// comment, so a scene whose name has such characters is copied to a plain name beside it
// (#include paths relative to it still work).
struct PovInput {
    fs::path file;                       // what povray reads: the scene, or its copy
    std::string arg;                     // +I's argument
    std::vector<std::string> libraries;  // Library_Path folders
    std::string error;
};

PovInput PrepareInput(const fs::path &pov, const fs::path &dir, const std::string &tag,
                      const PovRunOptions &options) {
    PovInput in{pov, pov.filename().string(), {}, {}};
    std::error_code ec;
    auto copyToPlainName = [&] {
        in.file = dir / (tag + ".pov");
        in.arg = tag + ".pov";
        fs::copy_file(pov, in.file, fs::copy_options::overwrite_existing, ec);
        if (ec) in.error = "cannot copy the scene to a plain name: " + ec.message();
    };
    if (!options.workDir.empty()) {
        // Run elsewhere: the scene by its full path, its folder searched for includes.
        in.libraries.push_back(pov.parent_path().string());
        for (const std::string &l : options.includePaths)
            in.libraries.push_back(fs::absolute(l, ec).string());
        bool safe = true;
        for (const auto &part : pov) safe = safe && (part == "/" || SafeName(part.string()));
        in.arg = pov.string();
        if (!safe) copyToPlainName();
    } else if (!SafeName(pov.filename().string())) {
        copyToPlainName();
    }
    return in;
}

std::vector<std::string> PovrayArgs(const PovRunOptions &options, const PovInput &in,
                                    const fs::path &tmp, int width, int height) {
    std::vector<std::string> args = {options.executable,
                                     "-D",
                                     options.verbose ? "+V" : "-V",
                                     "+I" + in.arg,
                                     "+O" + tmp.filename().string(),
                                     "+W" + std::to_string(width),
                                     "+H" + std::to_string(height),
                                     "-P",
                                     "-X"};
    if (const AdaptiveAntialias &aa = options.adaptive; aa.On()) {
        args.push_back("+A" + Fmt(aa.threshold));
        args.push_back("+AM" + std::to_string(aa.method));
        args.push_back("+R" + std::to_string(aa.depth));
        args.push_back(aa.jitter > 0 ? "+J" + Fmt(aa.jitter) : "-J");
        args.push_back("Antialias_Gamma=" + Fmt(aa.gamma));
    } else if (options.antialias > 1) {
        for (const char *a : {"+A0.0", "+AM1", "-J"}) args.push_back(a);
        args.push_back("+R" + std::to_string(options.antialias));
    } else {
        args.push_back("-A");
    }
    if (options.linear16) {
        args.push_back("+FN16");
        args.push_back("File_Gamma=1.0");
    } else {
        args.push_back("+FN8");
    }
    args.push_back("Display_Gamma=" + Fmt(options.displayGamma));
    if (options.threads > 0) args.push_back("+WT" + std::to_string(options.threads));
    // Library_Path="..." (quoted) keeps folders with spaces in one path.
    for (const std::string &l : in.libraries) args.push_back("Library_Path=\"" + l + "\"");
    for (const std::string &a : options.extraArgs) args.push_back(a);
    return args;
}

// What povray's exit says, once it has run to the end: Ok with the image moved to `out`, or why
// not in result->message.
void JudgeExit(int status, const fs::path &tmp, const fs::path &out, PovRunResult *result) {
    if (WIFEXITED(status)) result->exitCode = WEXITSTATUS(status);
    if (!WIFEXITED(status)) {
        const int sig = WTERMSIG(status);
        // On a full disk POV-Ray 3.7 aborts: "terminate called ... what(): Cannot access data".
        const std::string why = ErrorLine(result->output);
        result->message = "povray was killed by signal " + std::to_string(sig) + " (" +
                          strsignal(sig) + ") before it finished the image" +
                          (why.empty() ? "" : ": " + why);
    } else if (result->exitCode != 0) {
        const std::string why = ErrorLine(result->output);
        // No error line: its last words, so that a failure nobody can reproduce still says
        // something (one corpus test saw exit code 1 once, under load, with nothing kept).
        const std::string said = why.empty() ? LastLines(result->output, 3) : why;
        result->message = "povray failed with exit code " + std::to_string(result->exitCode) +
                          (said.empty() ? " and printed nothing" : ": " + said);
    } else if (!fs::is_regular_file(tmp)) {
        result->message = "povray exited 0 but wrote no image (is the disk full?)";
    } else if (std::string problem = PngProblem(tmp); !problem.empty()) {
        result->message = "povray exited 0 but " + problem + " (is the disk full?)";
    } else if (std::string err = MoveImage(tmp, out); !err.empty()) {
        result->message = err;
    } else {
        result->status = PovRunResult::Status::Ok;
    }
}

}  // namespace

PovRunResult RunPovray(const std::string &povFile, const std::string &outPng, int width, int height,
                       const PovRunOptions &options) {
    PovRunResult result;
    if (width <= 0 || height <= 0) {
        result.message = "image size must be positive";
        return result;
    }
    std::error_code ec;
    const fs::path pov = fs::absolute(povFile, ec);
    if (ec || !fs::is_regular_file(pov)) {
        result.message = "no such scene file: " + povFile;
        return result;
    }
    const fs::path out = fs::absolute(outPng, ec);
    const fs::path dir =
        options.workDir.empty() ? pov.parent_path() : fs::absolute(options.workDir, ec);
    const std::string tag = ".zs" + std::to_string(getpid()) + "_" + std::to_string(++counter);
    // A temporary name beside the scene: povray may only write there (or /tmp).
    const fs::path tmp = dir / (tag + ".png");
    const PovInput in = PrepareInput(pov, dir, tag, options);
    if (!in.error.empty()) {
        result.message = in.error;
        return result;
    }
    const fs::path input = in.file;
    // Whatever happens: the scene's copy, and the render state POV-Ray keeps beside its image
    // for +C (left behind when it fails, as on a full disk).
    struct Cleanup {
        fs::path copy, state;
        ~Cleanup() {
            std::error_code e;
            if (!copy.empty()) fs::remove(copy, e);
            fs::remove(state, e);
        }
    } cleanup{input == pov ? fs::path() : input, dir / (tag + ".pov-state")};

    std::vector<std::string> &args = result.args;
    args = PovrayArgs(options, in, tmp, width, height);

    std::vector<char *> argv;
    for (std::string &a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    int outPipe[2], errPipe[2];
    if (pipe2(outPipe, O_CLOEXEC) != 0 || pipe2(errPipe, O_CLOEXEC) != 0) {
        result.message = std::string("pipe: ") + std::strerror(errno);
        return result;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, outPipe[1], 1);
    posix_spawn_file_actions_adddup2(&actions, errPipe[1], 2);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());

    const auto t0 = std::chrono::steady_clock::now();
    pid_t pid = -1;
    // povray starts in `dir`: a relative path to it ("./povray") means from here, not from there.
    std::string exe = options.executable;
    if (exe.find('/') != std::string::npos) exe = fs::absolute(exe, ec).string();
    const int rc = posix_spawnp(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(outPipe[1]);
    close(errPipe[1]);
    if (rc != 0) {
        close(outPipe[0]);
        close(errPipe[0]);
        if (rc == ENOENT || rc == EACCES) {
            result.status = PovRunResult::Status::NotFound;
            result.message = "cannot run '" + options.executable + "' (" + std::strerror(rc) +
                             "): POV-Ray 3.7 is needed; install it with `apt-get install povray` "
                             "or give its path "
                             "with --povray";
        } else {
            result.message = "cannot start '" + options.executable + "': " + std::strerror(rc);
        }
        return result;
    }
    std::string so, se;
    std::optional<std::chrono::steady_clock::time_point> deadline;
    if (options.timeoutSeconds > 0)
        deadline = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(options.timeoutSeconds));
    const bool drained = Drain(outPipe[0], errPipe[0], &so, &se, deadline);
    if (!drained) StopChild(pid, InterruptSignal() ? InterruptSignal() : SIGTERM);
    const int status = drained ? Reap(pid) : 0;
    // Interrupted (here, or povray and zeroset both by a terminal's Ctrl-C): nothing is kept.
    if (int s = InterruptSignal()) {
        fs::remove(tmp, ec);
        throw Interrupted(s, "interrupted by " + SignalName(s) + " while POV-Ray rendered " +
                                 pov.filename().string());
    }
    result.wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.output = so + se;
    ParsePovrayOutput(result.output, &result);
    if (!drained) {
        fs::remove(tmp, ec);
        result.status = PovRunResult::Status::TimedOut;
        result.message = "povray was stopped after " + Fmt(options.timeoutSeconds) +
                         " s (the time limit) before it finished the image";
        return result;
    }

    JudgeExit(status, tmp, out, &result);
    fs::remove(tmp, ec);
    return result;
}

}  // namespace zs
