// LeakSanitizer's end-of-process check, run at the end of main() while every thread is idle, not
// from LSan's exit handler. Debian's OpenImageIO pulls in log4cplus (through GDCM), which starts a
// pool of four threads when the image module is loaded and stops them from its static destructors
// at exit; a thread exiting while LSan stops the world to scan the thread stacks crashed LSan's
// tracer (SIGSEGV) at the end of compare tests. Checked here, every leak is still reported and the
// process still fails on one; the check at exit is then skipped. A no-op without the sanitizer.
//
// "Idle" is made sure of, not assumed: the caller first joins its own background work (the image
// module's preload, image_module.h), and the check waits until the process's set of threads has
// stayed the same for 50 ms (a library thread still starting or ending is what the tracer trips
// on; CI saw one abort after a compare test had passed, 2026-12-23). Then the process ends with
// _Exit, past the exit handlers: there is nothing left to check, and the third-party thread pools'
// teardown is the window where the tracer crashed.
#pragma once

#include <dlfcn.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <system_error>
#include <thread>

extern "C" void __lsan_do_leak_check(void) __attribute__((weak));

namespace zs {

namespace detail {
inline std::set<std::string> Threads() {
    std::set<std::string> ids;
    std::error_code ec;
    for (std::filesystem::directory_iterator it("/proc/self/task", ec), end; !ec && it != end;
         it.increment(ec))
        ids.insert(it->path().filename().string());
    return ids;
}
}  // namespace detail

// Runs the check (when the sanitizer is linked in) and returns; EndAfterLeakCheck ends the process.
inline void CheckLeaksNow() {
    if (!__lsan_do_leak_check) return;
    // NOT checked: a process that loaded OpenImageIO (the image module). LSan's tracer then
    // reads a dynamic TLS block that LSan recorded wrongly (LSAN_OPTIONS=verbosity=1 shows
    // "DTLS 16 at 0x45b6-0x8000056b8" for the main thread) and dies with SIGSEGV, with every
    // other thread stopped or gone: reproducible on advanced/pawns.pov's compare (LLVM 16,
    // glibc 2.36). use_tls=0 would avoid it but reports thread_local buffers as leaks. Such a
    // process skips the check, and its leaks go unseen: README, "Sanitizers and fuzzing".
    if (void *oiio = dlopen("libOpenImageIO.so.2.4", RTLD_NOW | RTLD_NOLOAD)) {
        dlclose(oiio);
        return;
    }
    // log4cplus's pool of four threads, if the image module brought it in: stopped and joined
    // first, as its own exit handler would. With them idle but alive, LSan's tracer still
    // crashed now and then (SIGSEGV at a small address, 3 of 73 corpus compares on a loaded
    // machine, 2026-12-24). RTLD_NOLOAD: only if already loaded (by the module, RTLD_LOCAL).
    if (void *lib = dlopen("liblog4cplus-2.0.so.3", RTLD_NOW | RTLD_NOLOAD)) {
        if (void *f = dlsym(lib, "_ZN9log4cplus18shutdownThreadPoolEv"))
            reinterpret_cast<void (*)()>(f)();  // log4cplus::shutdownThreadPool()
        dlclose(lib);
    }
    std::set<std::string> last = detail::Threads();
    for (int stable = 0, tries = 0; stable < 5 && tries < 200; ++tries) {  // at most 2 s
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        std::set<std::string> now = detail::Threads();
        stable = now == last ? stable + 1 : 0;
        last = std::move(now);
    }
    __lsan_do_leak_check();
}

// The end of main in the programs that call CheckLeaksNow: with the sanitizer, flush and _Exit
// (see above); without it, a normal return of rc.
inline int EndAfterLeakCheck(int rc) {
    if (!__lsan_do_leak_check) return rc;
    std::fflush(nullptr);
    std::_Exit(rc);
}

}  // namespace zs
