// Runs povray with posix_spawnp (no shell) and parses its statistics. Option meanings from
// POV-Ray 3.7's documentation and backend/render/tracetask.cpp (antialiasing).
#include "exporters/pov/pov_runner.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <regex>
#include <sstream>

extern char **environ;

namespace zs {

namespace {

namespace fs = std::filesystem;

std::string Fmt(double v) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.6g", v);
    return buf;
}

// Reads both pipes to their ends without letting either fill up and block povray.
void Drain(int outFd, int errFd, std::string *out, std::string *err) {
    pollfd fds[2] = {{outFd, POLLIN, 0}, {errFd, POLLIN, 0}};
    std::string *dst[2] = {out, err};
    int open = 2;
    char buf[65536];
    while (open > 0) {
        if (poll(fds, 2, -1) < 0) {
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
    const fs::path dir = options.workDir.empty() ? pov.parent_path() : fs::absolute(options.workDir, ec);
    const std::string tag = ".zs" + std::to_string(getpid()) + "_" + std::to_string(++counter);
    // A temporary name beside the scene: povray may only write there (or /tmp).
    const fs::path tmp = dir / (tag + ".png");
    // POV-Ray's own option parser splits on spaces and treats ';' as a comment, so a scene
    // whose name has such characters is copied to a plain name beside it (#include paths
    // relative to it still work).
    fs::path input = pov;
    std::string inputArg = pov.filename().string();
    std::vector<std::string> libraries;
    if (!options.workDir.empty()) {
        // Run elsewhere: the scene by its full path, its folder searched for includes.
        libraries.push_back(pov.parent_path().string());
        for (const std::string &l : options.includePaths) libraries.push_back(fs::absolute(l, ec).string());
        bool safe = true;
        for (const auto &part : pov) safe = safe && (part == "/" || SafeName(part.string()));
        inputArg = pov.string();
        if (!safe) {
            input = dir / (tag + ".pov");
            inputArg = input.filename().string();
            fs::copy_file(pov, input, fs::copy_options::overwrite_existing, ec);
            if (ec) {
                result.message = "cannot copy the scene to a plain name: " + ec.message();
                return result;
            }
        }
    } else if (!SafeName(pov.filename().string())) {
        inputArg = tag + ".pov";
        input = dir / (tag + ".pov");
        fs::copy_file(pov, input, fs::copy_options::overwrite_existing, ec);
        if (ec) {
            result.message = "cannot copy the scene to a plain name: " + ec.message();
            return result;
        }
    }
    struct Cleanup {
        fs::path copy;
        ~Cleanup() {
            std::error_code e;
            if (!copy.empty()) fs::remove(copy, e);
        }
    } cleanup{input == pov ? fs::path() : input};

    std::vector<std::string> &args = result.args;
    args = {options.executable,
            "-D",
            "-V" /* replaced below */,
            "+I" + inputArg,
            "+O" + tmp.filename().string(),
            "+W" + std::to_string(width),
            "+H" + std::to_string(height),
            "-P",
            "-X"};
    args[2] = options.verbose ? "+V" : "-V";
    if (options.antialias > 1) {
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
    for (const std::string &l : libraries) args.push_back("Library_Path=\"" + l + "\"");
    for (const std::string &a : options.extraArgs) args.push_back(a);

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
    const int rc =
        posix_spawnp(&pid, options.executable.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(outPipe[1]);
    close(errPipe[1]);
    if (rc != 0) {
        close(outPipe[0]);
        close(errPipe[0]);
        if (rc == ENOENT || rc == EACCES) {
            result.status = PovRunResult::Status::NotFound;
            result.message = "cannot run '" + options.executable + "' (" + std::strerror(rc) +
                             "): POV-Ray 3.7 is needed; install it with `apt-get install povray`";
        } else {
            result.message = "cannot start '" + options.executable + "': " + std::strerror(rc);
        }
        return result;
    }
    std::string so, se;
    Drain(outPipe[0], errPipe[0], &so, &se);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    result.wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.output = so + se;
    ParsePovrayOutput(result.output, &result);

    if (WIFEXITED(status)) result.exitCode = WEXITSTATUS(status);
    if (!WIFEXITED(status)) {
        result.message = "povray was killed by signal " + std::to_string(WTERMSIG(status));
    } else if (result.exitCode != 0) {
        // The parser's complaint is the most useful line: "Parse Error: ..." or "... error".
        std::string why;
        std::istringstream in(result.output);
        for (std::string l; std::getline(in, l);)
            if (l.find("Error") != std::string::npos || l.find("error") != std::string::npos) {
                why = l;
                break;
            }
        result.message = "povray failed with exit code " + std::to_string(result.exitCode) +
                         (why.empty() ? "" : ": " + why);
    } else if (!fs::is_regular_file(tmp)) {
        result.message = "povray exited 0 but wrote no image";
    } else {
        fs::rename(tmp, out, ec);
        if (ec) {  // another file system: copy, then remove
            ec.clear();
            fs::copy_file(tmp, out, fs::copy_options::overwrite_existing, ec);
        }
        if (ec)
            result.message = "cannot move the image to " + out.string() + ": " + ec.message();
        else
            result.status = PovRunResult::Status::Ok;
    }
    fs::remove(tmp, ec);
    return result;
}

}  // namespace zs
