// Runs the built zeroset (ZEROSET_EXE, else the build folder's) through the shell, for the
// command-line tests: exit status and the merged stdout and stderr.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace zs::test {

struct RunResult {
    int status = -1;
    std::string output;  // stdout and stderr
};

// Arguments go through the shell: quote paths that may hold spaces.
inline RunResult RunZeroset(const std::string &args) {
    const char *exe = std::getenv("ZEROSET_EXE");
    std::string cmd = std::string(exe ? exe : ZEROSET_BINARY_DIR "/zeroset") + " " + args + " 2>&1";
    RunResult r;
    FILE *p = popen(cmd.c_str(), "r");
    if (!p) return r;
    std::array<char, 4096> buf;
    size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
    int st = pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return r;
}

}  // namespace zs::test
