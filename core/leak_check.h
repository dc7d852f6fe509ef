// LeakSanitizer's end-of-process check, run at the end of main() (after the caller has joined its
// own background work: the image module's preload, image_module.h), not from LSan's exit handler;
// the process then ends with _Exit, past the libraries' exit handlers (log4cplus, loaded with
// Debian's OpenImageIO, stops its thread pool from a static destructor, which crashes LSan's
// tracer at exit). A leak is reported and fails the process. A no-op without the sanitizer.
//
// Every process is checked, those that loaded OpenImageIO (the image module) included: what
// crashes LeakSanitizer's tracer in them is LLVM 16's misreading of a dynamic TLS block, which the
// build's default options turn off (core/sanitizer_options.cpp; tests/sanitize/dtls_probe.cpp).
#pragma once

#include <cstdio>
#include <cstdlib>

extern "C" void __lsan_do_leak_check(void) __attribute__((weak));

namespace zs {

// Runs the check (when the sanitizer is linked in) and returns; EndAfterLeakCheck ends the process.
inline void CheckLeaksNow() {
    if (!__lsan_do_leak_check) return;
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
