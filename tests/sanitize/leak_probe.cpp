// A process that leaks on purpose after loading the image module (whose libraries leave idle
// threads running): the sanitizer suite expects LeakSanitizer's report from it, so the suite
// shows that leak checking is on and works with those threads alive (core/leak_check.h).
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/leak_check.h"
#include "core/render/image_io.h"

namespace {

// The leak, in its own frame; the pointer is dropped, and the stack it may have passed through is
// overwritten, so that LeakSanitizer's conservative scan cannot find it anywhere.
[[gnu::noinline]] void Leak() {
    static int *volatile kept = nullptr;
    kept = new int[4];
    kept = nullptr;
}
[[gnu::noinline]] void ScrubStack() {
    volatile char junk[4096];
    for (char &c : const_cast<char(&)[4096]>(junk)) c = 0;
}

}  // namespace

int main() {
    zs::Image image;
    std::string error;
    zs::ReadImage("/nonexistent/leak_probe.png", &image, &error);  // loads the module
    int threads = 0;
    for (const auto &t : std::filesystem::directory_iterator("/proc/self/task"))
        threads += !t.path().empty();
    std::printf("leak_probe: %d threads alive\n", threads);
    Leak();
    ScrubStack();
    zs::CheckLeaksNow();
    return 0;
}
