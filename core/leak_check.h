// LeakSanitizer's end-of-process check, run at the end of main() (after the caller has joined its
// own background work: the image module's preload, image_module.h), not from LSan's exit handler;
// the process then ends with _Exit, past the libraries' exit handlers (log4cplus, loaded with
// Debian's OpenImageIO, stops its thread pool from a static destructor, which crashed LSan's
// tracer at exit). A leak is reported and fails the process. A no-op without the sanitizer.
//
// NOT checked: a process that loaded OpenImageIO (the image module). LSan's tracer then reads a
// dynamic TLS block that LSan recorded wrongly (LSAN_OPTIONS=verbosity=1 shows "DTLS 16 at
// 0x45b6-0x8000056b8" for the main thread) and dies with SIGSEGV, also with log4cplus's threads
// shut down and the thread set stable: it was reproducible on advanced/pawns.pov's compare (LLVM 16,
// glibc 2.36). use_tls=0 would avoid it but reports thread_local buffers as leaks. Such a process
// skips the check, and its leaks go unseen (README, "Sanitizers and fuzzing"). compare is not one:
// it reads PNGs and compares images without the module (image_png.h, image_compare.h).
#pragma once

#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>

extern "C" void __lsan_do_leak_check(void) __attribute__((weak));

namespace zs {

// Runs the check (when the sanitizer is linked in) and returns; EndAfterLeakCheck ends the process.
inline void CheckLeaksNow() {
    if (!__lsan_do_leak_check) return;
    // RTLD_NOLOAD: a handle only if the library is already loaded (by the module, RTLD_LOCAL).
    if (void *oiio = dlopen("libOpenImageIO.so.2.4", RTLD_NOW | RTLD_NOLOAD)) {
        dlclose(oiio);
        return;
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
