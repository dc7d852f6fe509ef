// Chaos at the edges: POV-Ray missing, killed, or writing a cut-off image; a full disk under render
// and compare; SIGINT and SIGTERM during a render. Each must give a clear message, a non-zero exit
// status and leave no partial output. The built `zeroset` runs as a child process (fork + exec, no
// shell), so that signals and resource limits reach it as from a shell. POV-Ray is played by small
// shell scripts, so these tests do not need it installed.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/test_output.h"

extern char **environ;

namespace {

namespace fs = std::filesystem;

std::string ZerosetExe() {
    const char *exe = std::getenv("ZEROSET_EXE");
    return exe ? exe : ZEROSET_BINARY_DIR "/zeroset";
}

fs::path TempDir(const std::string &name) { return zs::FreshTestOutputDir("cli-chaos", name); }

std::string ReadFile(const fs::path &p) {
    std::ifstream f(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void WriteFile(const fs::path &p, const std::string &text) { std::ofstream(p) << text; }

// Every file and folder below `dir`, as paths relative to it: what a failed command left.
std::vector<std::string> Contents(const fs::path &dir) {
    std::vector<std::string> names;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
         it.increment(ec))
        names.push_back(fs::relative(it->path(), dir).string());
    return names;
}

std::string Join(const std::vector<std::string> &v) {
    std::string s;
    for (const std::string &x : v) s += (s.empty() ? "" : ", ") + x;
    return s.empty() ? "(nothing)" : s;
}

const char *kSphere =
    "zeroset: 1\ncamera: {location: [0, 0, -4], look_at: [0, 0, 0]}\n"
    "lights: [{position: [5, 5, -5]}]\nobjects:\n  - sphere: {radius: 1}\n";

// A stand-in for povray: a shell script that finds its +O<image> argument as $out and runs `body`.
fs::path FakePovray(const fs::path &dir, const std::string &body) {
    fs::path p = dir / "fake-povray";
    WriteFile(p, "#!/bin/sh\nfor a; do case $a in +O*) out=${a#+O};; esac; done\n" + body + "\n");
    fs::permissions(p, fs::perms::owner_all);
    return p;
}

struct Exit {
    int code = -1;    // the exit status, -1 if killed
    int signal = 0;   // the signal that killed it, 0 if it exited
    std::string log;  // stdout and stderr
};

// `zeroset args...` started as a child, its output going to a log file. Options: extra
// environment variables, and a file size limit (RLIMIT_FSIZE, with SIGXFSZ ignored so that a write
// over it fails with EFBIG, as on a full disk).
class Zeroset {
  public:
    Zeroset(const std::vector<std::string> &args, const fs::path &log,
            const std::map<std::string, std::string> &env = {}, rlim_t fileSizeLimit = 0)
        : log_(log) {
        // Everything the child needs is built before fork: after it, only exec-safe calls.
        std::vector<std::string> argv = {ZerosetExe()};
        argv.insert(argv.end(), args.begin(), args.end());
        std::vector<std::string> envs;
        for (char **e = environ; *e; ++e) {
            std::string kv = *e;
            if (!env.count(kv.substr(0, kv.find('=')))) envs.push_back(kv);
        }
        for (const auto &[k, v] : env) envs.push_back(k + "=" + v);
        std::vector<char *> av, ev;
        for (std::string &a : argv) av.push_back(a.data());
        for (std::string &e : envs) ev.push_back(e.data());
        av.push_back(nullptr);
        ev.push_back(nullptr);
        const std::string logPath = log.string();
        pid_ = fork();
        if (pid_ == 0) {
            int fd = open(logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (fd < 0) _exit(126);
            dup2(fd, 1);
            dup2(fd, 2);
            if (fileSizeLimit > 0) {
                rlimit rl{fileSizeLimit, fileSizeLimit};
                signal(SIGXFSZ, SIG_IGN);  // kept across exec
                if (setrlimit(RLIMIT_FSIZE, &rl) != 0) _exit(125);
            }
            execve(av[0], av.data(), ev.data());
            _exit(127);
        }
    }
    ~Zeroset() {
        if (pid_ > 0 && !done_) {
            kill(pid_, SIGKILL);
            Wait();
        }
    }
    pid_t Pid() const { return pid_; }
    std::string Log() const { return ReadFile(log_); }

    // Polls the log until `ready` holds for it (true), or the process ends first (false). The
    // deadline only keeps a broken build from hanging the suite.
    bool WaitForLog(const std::function<bool(const std::string &)> &ready) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
        while (std::chrono::steady_clock::now() < deadline) {
            if (ready(Log())) return true;
            int status = 0;
            if (waitpid(pid_, &status, WNOHANG) == pid_) {
                done_ = true;
                status_ = status;
                return false;
            }
            usleep(2000);
        }
        return false;
    }

    Exit Wait() {
        if (!done_) {
            while (waitpid(pid_, &status_, 0) < 0 && errno == EINTR) {
            }
            done_ = true;
        }
        Exit e;
        if (WIFEXITED(status_)) e.code = WEXITSTATUS(status_);
        if (WIFSIGNALED(status_)) e.signal = WTERMSIG(status_);
        e.log = Log();
        return e;
    }

  private:
    fs::path log_;
    pid_t pid_ = -1;
    bool done_ = false;
    int status_ = 0;
};

Exit RunZeroset(const std::vector<std::string> &args, const fs::path &log,
                const std::map<std::string, std::string> &env = {}, rlim_t fileSizeLimit = 0) {
    return Zeroset(args, log, env, fileSizeLimit).Wait();
}

bool Contains(const std::string &text, const std::string &what) {
    return text.find(what) != std::string::npos;
}

// ---- POV-Ray missing, killed, or writing a broken image ------------------------------------

// `zeroset compare` with `povray` standing in for POV-Ray, in a folder of its own whose `tmp`
// is TMPDIR; with `report`, --report <dir>/report (a folder compare must create).
struct CompareRun {
    fs::path dir;
    Exit exit;
};

CompareRun Compare(const std::string &name, const std::string &povray, bool report,
                   std::map<std::string, std::string> env = {}) {
    CompareRun r{TempDir(name), {}};
    WriteFile(r.dir / "s.yaml", kSphere);
    fs::create_directories(r.dir / "tmp");
    env["TMPDIR"] = (r.dir / "tmp").string();
    std::vector<std::string> args = {
        "compare", (r.dir / "s.yaml").string(), "--width", "16", "--height", "12", "--povray",
        povray};
    if (report) {
        args.push_back("--report");
        args.push_back((r.dir / "report").string());
    }
    r.exit = RunZeroset(args, r.dir / "log.txt", env);
    return r;
}

// Exit status 2, the message, and nothing left: no report folder, an empty TMPDIR.
void ExpectCleanFailure(const CompareRun &r, const std::string &message) {
    EXPECT_EQ(r.exit.code, 2) << r.exit.log;
    EXPECT_TRUE(Contains(r.exit.log, "zeroset: error: POV-Ray could not render the beauty image"))
        << r.exit.log;
    EXPECT_TRUE(Contains(r.exit.log, message)) << r.exit.log;
    EXPECT_FALSE(fs::exists(r.dir / "report")) << Join(Contents(r.dir / "report"));
    EXPECT_TRUE(Contents(r.dir / "tmp").empty()) << Join(Contents(r.dir / "tmp"));
}

TEST(ChaosPovray, NotOnPathSaysWhatToInstall) {
    const std::string empty = TempDir("no-povray-path").string();  // a PATH with no povray
    CompareRun r = Compare("no-povray", "povray", true, {{"PATH", empty}});
    ExpectCleanFailure(r, "cannot run 'povray' (No such file or directory)");
    EXPECT_TRUE(Contains(r.exit.log, "apt-get install povray")) << r.exit.log;
}

TEST(ChaosPovray, MissingExecutableGivenByPath) {
    CompareRun r = Compare("missing-povray", "/nonexistent/bin/povray", false);
    ExpectCleanFailure(r, "cannot run '/nonexistent/bin/povray'");
}

TEST(ChaosPovray, KilledMidRender) {
    const fs::path dir = TempDir("killed-bin");
    CompareRun r = Compare("killed",
                           FakePovray(dir,
                                      "printf '\\211PNG\\r\\n\\032\\npartial' > \"$out\"\n"
                                      "kill -9 $$")
                               .string(),
                           true);
    ExpectCleanFailure(r, "povray was killed by signal 9");
}

TEST(ChaosPovray, ExitZeroWithTruncatedPng) {
    const fs::path dir = TempDir("truncated-bin");
    // The signature and the start of an IHDR chunk, as a full disk would leave it.
    CompareRun r = Compare("truncated",
                           FakePovray(dir,
                                      "printf '\\211PNG\\r\\n\\032\\n\\0\\0\\0\\rIHDR' > "
                                      "\"$out\"\nexit 0")
                               .string(),
                           true);
    ExpectCleanFailure(r, "povray exited 0 but its image is truncated");
}

TEST(ChaosPovray, ExitZeroWithNoImage) {
    const fs::path dir = TempDir("no-image-bin");
    // Given relative to here (povray runs in another folder): found all the same.
    const fs::path povray = fs::relative(FakePovray(dir, "exit 0"));
    ASSERT_TRUE(povray.is_relative()) << povray;
    CompareRun r = Compare("no-image", povray.string(), true);
    ExpectCleanFailure(r, "povray exited 0 but wrote no image");
}

TEST(ChaosPovray, ImageOfTheWrongSize) {
    const fs::path dir = TempDir("wrong-size-bin");
    WriteFile(dir / "s.yaml", kSphere);
    Exit made = RunZeroset({"render", (dir / "s.yaml").string(), "-o", (dir / "small.png").string(),
                            "--width", "8", "--height", "6", "-q"},
                           dir / "log.txt");
    ASSERT_EQ(made.code, 0) << made.log;
    CompareRun r = Compare("wrong-size", FakePovray(dir, "exec cp \"$ZS_PNG\" \"$out\"").string(),
                           true, {{"ZS_PNG", (dir / "small.png").string()}});
    EXPECT_EQ(r.exit.code, 2) << r.exit.log;
    EXPECT_TRUE(Contains(r.exit.log, "POV-Ray's beauty image is 8x6, expected 16x12"))
        << r.exit.log;
    EXPECT_FALSE(fs::exists(r.dir / "report")) << Join(Contents(r.dir / "report"));
    EXPECT_TRUE(Contents(r.dir / "tmp").empty()) << Join(Contents(r.dir / "tmp"));
}

// SIGINT while POV-Ray renders: povray is stopped and its partial image removed; the report says
// what was done (nothing compared yet) and that the compare was stopped.
TEST(ChaosPovray, InterruptedWhilePovrayRenders) {
    const fs::path dir = TempDir("interrupt-pov-bin");
    const fs::path started = dir / "started";
    // Writes part of an image, says its pid (exec keeps it), and waits to be stopped.
    const fs::path povray = FakePovray(
        dir,
        "printf '\\211PNG\\r\\n\\032\\npartial' > \"$out\"\necho $$ > \"$ZS_STARTED.tmp\"\n"
        "mv \"$ZS_STARTED.tmp\" \"$ZS_STARTED\"\nexec sleep 30");
    const fs::path run = TempDir("interrupt-pov");
    WriteFile(run / "s.yaml", kSphere);
    fs::create_directories(run / "tmp");
    Zeroset z({"compare", (run / "s.yaml").string(), "--width", "16", "--height", "12", "--povray",
               povray.string(), "--report", (run / "report").string()},
              run / "log.txt",
              {{"TMPDIR", (run / "tmp").string()}, {"ZS_STARTED", started.string()}});
    ASSERT_TRUE(z.WaitForLog([&](const std::string &) { return fs::exists(started); })) << z.Log();
    const pid_t povrayPid = std::stoi(ReadFile(started));
    ASSERT_EQ(kill(z.Pid(), SIGINT), 0);
    Exit e = z.Wait();
    EXPECT_EQ(e.code, 130) << e.log;
    EXPECT_TRUE(Contains(e.log, "zeroset: interrupted by SIGINT while POV-Ray rendered")) << e.log;
    ASSERT_TRUE(fs::exists(run / "report" / "report.html")) << Join(Contents(run / "report"));
    const std::string html = ReadFile(run / "report" / "report.html");
    EXPECT_TRUE(Contains(html, "INCOMPLETE (interrupted by SIGINT while POV-Ray rendered")) << html;
    for (const std::string &f : Contents(run / "report"))
        EXPECT_FALSE(Contains(f, ".raw.png")) << "POV-Ray's partial image was kept: " << f;
    EXPECT_TRUE(Contains(e.log, "the report so far: ")) << e.log;
    EXPECT_TRUE(Contents(run / "tmp").empty()) << Join(Contents(run / "tmp"));
    // The stand-in was stopped and reaped, not left running.
    EXPECT_NE(kill(povrayPid, 0), 0) << "povray (pid " << povrayPid << ") still runs";
}

// `export` to standard output redirected to a full disk (/dev/full): an error, not a silent loss.
TEST(ChaosDisk, ExportToAFullStandardOutput) {
    if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this system";
    const fs::path d = TempDir("full-stdout");
    WriteFile(d / "s.yaml", kSphere);
    const std::string cmd = ZerosetExe() + " export '" + (d / "s.yaml").string() +
                            "' > /dev/full 2> '" + (d / "log.txt").string() + "'";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << status;
    EXPECT_EQ(WEXITSTATUS(status), 1);
    const std::string log = ReadFile(d / "log.txt");
    EXPECT_TRUE(Contains(log,
                         "zeroset: error: cannot write to standard output: No space left on "
                         "device"))
        << log;
}

// ---- SIGINT and SIGTERM during a render ------------------------------------------------------

// A render of the built-in showcase that takes seconds on one thread: interrupted after its
// first tile, long before it could finish.
std::vector<std::string> SlowRender(const fs::path &out) {
    return {"render", "-o",        out.string(), "--width",    "1280", "--height",
            "960",    "--threads", "1",          "--progress", "lines"};
}

bool FirstTileDone(const std::string &log) { return Contains(log, "progress 1 "); }

void ExpectInterruptedRender(int sig, int expectedExit, const std::string &name) {
    const fs::path d = TempDir(name);
    Zeroset z(SlowRender(d / "out.png"), d / "log.txt");
    ASSERT_TRUE(z.WaitForLog(FirstTileDone)) << z.Log();
    ASSERT_EQ(kill(z.Pid(), sig), 0);
    Exit e = z.Wait();
    EXPECT_EQ(e.code, expectedExit) << e.log;
    EXPECT_TRUE(Contains(e.log, "zeroset: interrupted by " +
                                    std::string(sig == SIGINT ? "SIGINT" : "SIGTERM") +
                                    " while rendering"))
        << e.log;
    EXPECT_FALSE(Contains(e.log, "progress 4800 4800")) << "the render was not stopped";
    std::vector<std::string> left = Contents(d);
    EXPECT_EQ(left, std::vector<std::string>{"log.txt"}) << Join(left);
}

TEST(ChaosSignal, SigintDuringRenderExits130AndLeavesNothing) {
    ExpectInterruptedRender(SIGINT, 130, "sigint");
}

TEST(ChaosSignal, SigtermDuringRenderExits143AndLeavesNothing) {
    ExpectInterruptedRender(SIGTERM, 143, "sigterm");
}

// --frames: the frames finished before the interrupt stay, the one being rendered is not written.
TEST(ChaosSignal, SigintDuringFramesKeepsTheFinishedOnes) {
    const fs::path d = TempDir("sigint-frames");
    Zeroset z({"render", "-o", (d / "f.png").string(), "--frames", "0..2", "--width", "400",
               "--height", "300", "--threads", "1", "--progress", "lines"},
              d / "log.txt");
    // Each frame starts with "progress 0 <tiles>": the second one means frame 0 is written.
    auto secondFrameStarted = [](const std::string &log) {
        size_t first = log.find("progress 0 ");
        return first != std::string::npos &&
               log.find("progress 0 ", first + 1) != std::string::npos;
    };
    ASSERT_TRUE(z.WaitForLog(secondFrameStarted)) << z.Log();
    ASSERT_EQ(kill(z.Pid(), SIGINT), 0);
    Exit e = z.Wait();
    EXPECT_EQ(e.code, 130) << e.log;
    EXPECT_TRUE(Contains(e.log, "zeroset: interrupted by SIGINT")) << e.log;
    std::vector<std::string> left = Contents(d);
    std::sort(left.begin(), left.end());
    EXPECT_EQ(left, (std::vector<std::string>{"f.0000.png", "log.txt"})) << Join(left);
}

// ---- A full disk -------------------------------------------------------------------------------

// A tmpfs of 200 KiB mounted at `dir` (root only), filled so that only `freeBytes` remain;
// unmounted at the end.
class SmallDisk {
  public:
    SmallDisk(const fs::path &dir, size_t freeBytes) : dir_(dir) {
        fs::create_directories(dir);
        if (mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=200k") != 0) {
            error_ = std::string("mount -t tmpfs: ") + std::strerror(errno);
            return;
        }
        mounted_ = true;
        // Written until the disk is full, then shortened by freeBytes.
        const fs::path filler = dir / "filler";
        int fd = open(filler.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        std::vector<char> block(4096, 'x');
        off_t size = 0;
        for (ssize_t n; (n = write(fd, block.data(), block.size())) > 0;) size += n;
        if (ftruncate(fd, std::max<off_t>(0, size - off_t(freeBytes))) != 0) error_ = "ftruncate";
        close(fd);
    }
    ~SmallDisk() {
        if (mounted_) umount2(dir_.c_str(), MNT_DETACH);
    }
    // "" if mounted, else why not.
    const std::string &Error() const { return error_; }

  private:
    fs::path dir_;
    bool mounted_ = false;
    std::string error_;
};

// The outputs a render writes itself (PNG, EXR, the Blender layout) and through OpenImageIO (TIFF).
const std::vector<std::vector<std::string>> kOutputs = {
    {"out.png"}, {"out.exr"}, {"layers.exr", "--exr-layout", "blender"}, {"out.tif"}};

void ExpectRenderFailsCleanly(const fs::path &disk, const fs::path &logDir, rlim_t fileSizeLimit,
                              const std::string &why) {
    for (const std::vector<std::string> &o : kOutputs) {
        std::vector<std::string> args = {
            "render", "-o", (disk / o[0]).string(), "--width", "160", "--height", "120", "-q"};
        args.insert(args.end(), o.begin() + 1, o.end());
        Exit e = RunZeroset(args, logDir / ("log-" + o[0] + ".txt"), {}, fileSizeLimit);
        EXPECT_EQ(e.code, 1) << o[0] << ": " << e.log;
        EXPECT_TRUE(
            Contains(e.log, "zeroset: error: writing '" + (disk / o[0]).string() + "' failed"))
            << o[0] << ": " << e.log;
        EXPECT_TRUE(Contains(e.log, why)) << o[0] << ": " << e.log;
        EXPECT_FALSE(fs::exists(disk / o[0])) << o[0];
    }
    std::vector<std::string> left = Contents(disk);
    std::erase(left, "filler");
    EXPECT_TRUE(left.empty()) << Join(left);
}

bool Root() { return geteuid() == 0; }

// A fresh folder for a SmallDisk at <folder>/disk, after unmounting one that a killed earlier run
// left mounted (which would make the folder impossible to remove).
fs::path DiskTestDir(const std::string &name) {
    const fs::path d = fs::path(ZEROSET_BINARY_DIR) / "test-output/cli-chaos" / name;
    umount2((d / "disk").c_str(), MNT_DETACH);
    return TempDir(name);
}

TEST(ChaosDisk, RenderOnAFullTmpfs) {
    if (!Root())
        GTEST_SKIP() << "mounting a tmpfs needs root; RenderOverTheFileSizeLimit covers "
                        "the same writes";
    const fs::path d = DiskTestDir("full-render");
    SmallDisk disk(d / "disk", 4096);
    ASSERT_EQ(disk.Error(), "") << "running as root, but cannot make a full disk";
    ExpectRenderFailsCleanly(d / "disk", d, 0, "No space left on device");
}

TEST(ChaosDisk, RenderOverTheFileSizeLimit) {
    const fs::path d = TempDir("fsize-render");
    fs::create_directories(d / "out");
    ExpectRenderFailsCleanly(d / "out", d, 4096, "File too large");
}

// An image written, then its normal AOV over the limit (16-bit RGB, the largest): the image and
// the AOVs already written are removed again, so no half set of outputs is left.
TEST(ChaosDisk, AFailedAovRemovesTheImageWrittenBeforeIt) {
    const fs::path d = TempDir("fsize-aov");
    WriteFile(d / "s.yaml", kSphere);
    fs::create_directories(d / "out");
    Exit e = RunZeroset({"render", (d / "s.yaml").string(), "-o", (d / "out" / "a.png").string(),
                         "--width", "64", "--height", "48", "--aov", "depth,normal,mask", "-q"},
                        d / "log.txt", {}, 2048);
    EXPECT_EQ(e.code, 1) << e.log;
    EXPECT_TRUE(Contains(e.log, "a.normal.png' failed: ")) << e.log;
    EXPECT_TRUE(Contains(e.log, "File too large")) << e.log;
    EXPECT_TRUE(Contents(d / "out").empty()) << Join(Contents(d / "out"));
}

// compare on a full disk, with --report there and with TMPDIR there: POV-Ray's own writes fail.
// Uses the real povray when it is installed (it aborts on a full disk), else a stand-in that
// copies an image.
TEST(ChaosDisk, CompareOnAFullTmpfs) {
    if (!Root())
        GTEST_SKIP() << "mounting a tmpfs needs root; CompareReportOverTheFileSizeLimit "
                        "covers zeroset's own report writes";
    const fs::path d = DiskTestDir("full-compare");
    WriteFile(d / "s.yaml", kSphere);
    Exit made = RunZeroset({"render", (d / "s.yaml").string(), "-o", (d / "pov.png").string(),
                            "--width", "80", "--height", "60", "-q"},
                           d / "log-made.txt");
    ASSERT_EQ(made.code, 0) << made.log;
    const fs::path fake = FakePovray(d, "exec cp \"$ZS_PNG\" \"$out\"");
    std::vector<std::string> povrays = {fake.string()};
    if (std::system("command -v povray > /dev/null 2>&1") == 0) povrays.push_back("povray");
    fs::create_directories(d / "tmp");
    for (const std::string &povray : povrays)
        for (bool report : {true, false}) {
            SmallDisk disk(d / "disk", 8192);
            ASSERT_EQ(disk.Error(), "") << "running as root, but cannot make a full disk";
            std::vector<std::string> args = {
                "compare", (d / "s.yaml").string(), "--povray", povray, "--width", "80", "--height",
                "60"};
            if (report) args.insert(args.end(), {"--report", (d / "disk" / "report").string()});
            const std::string tmp = (report ? d / "tmp" : d / "disk").string();
            Exit e = RunZeroset(args, d / "log.txt",
                                {{"ZS_PNG", (d / "pov.png").string()}, {"TMPDIR", tmp}});
            const std::string what = povray + (report ? " --report" : " TMPDIR") + ": ";
            EXPECT_EQ(e.code, 2) << what << e.log;
            // Whichever write meets the full disk first: POV-Ray's image or a scene file.
            EXPECT_TRUE(Contains(e.log, "zeroset: error: POV-Ray could not render") ||
                        Contains(e.log, "No space left on device"))
                << what << e.log;
            std::vector<std::string> left = Contents(d / "disk");
            std::erase(left, "filler");
            EXPECT_TRUE(left.empty()) << what << Join(left);
            EXPECT_TRUE(Contents(d / "tmp").empty()) << what << Join(Contents(d / "tmp"));
        }
}

// The report's own files over the size limit: POV-Ray's small images pass, report.html (~4 KB)
// does not; the half-written report is removed and so is the folder compare created for it.
TEST(ChaosDisk, CompareReportOverTheFileSizeLimit) {
    const fs::path d = TempDir("fsize-compare");
    WriteFile(d / "s.yaml", kSphere);
    Exit made = RunZeroset({"render", (d / "s.yaml").string(), "-o", (d / "pov.png").string(),
                            "--width", "32", "--height", "24", "-q"},
                           d / "log-made.txt");
    ASSERT_EQ(made.code, 0) << made.log;
    const fs::path fake = FakePovray(d, "exec cp \"$ZS_PNG\" \"$out\"");
    Exit e = RunZeroset({"compare", (d / "s.yaml").string(), "--povray", fake.string(), "--width",
                         "32", "--height", "24", "--report", (d / "report").string()},
                        d / "log.txt", {{"ZS_PNG", (d / "pov.png").string()}}, 2048);
    EXPECT_EQ(e.code, 2) << e.log;
    EXPECT_TRUE(Contains(e.log, "zeroset: error: the report was not written: cannot write"))
        << e.log;
    EXPECT_TRUE(Contains(e.log, "report.html")) << e.log;
    EXPECT_TRUE(Contains(e.log, "File too large")) << e.log;
    EXPECT_FALSE(fs::exists(d / "report")) << Join(Contents(d / "report"));
}

}  // namespace
