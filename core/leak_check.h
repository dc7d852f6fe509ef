// LeakSanitizer's end-of-process check, run at the end of main() while every thread is idle, not
// from LSan's exit handler. Debian's OpenImageIO pulls in log4cplus (through GDCM), which starts a
// pool of four threads when the image module is loaded and stops them from its static destructors
// at exit; a thread exiting while LSan stops the world to scan the thread stacks crashed LSan's
// tracer (SIGSEGV) at the end of compare tests. Checked here, every leak is still reported and the
// process still fails on one; the check at exit is then skipped. A no-op without the sanitizer.
#pragma once

extern "C" void __lsan_do_leak_check(void) __attribute__((weak));

namespace zs {

inline void CheckLeaksNow() {
    if (__lsan_do_leak_check) __lsan_do_leak_check();
}

}  // namespace zs
