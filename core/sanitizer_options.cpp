// The sanitizer runtime's options that every program of the sanitizer build starts with (linked
// into each executable by zeroset_sanitizer_options() in CMakeLists.txt; ASAN_OPTIONS in the
// environment adds to them and overrides them).
//
// intercept_tls_get_addr=0. LLVM 16's runtime intercepts __tls_get_addr to record where each
// thread's dynamic TLS blocks are (those of libraries loaded with dlopen, as the image module's
// OpenImageIO and its dependencies are), so that LeakSanitizer can scan them for pointers. It
// recognises a block by a header that glibc before 2.25 put in front of it: a block whose address
// is 16 bytes past a page boundary is taken to carry one, and the two words before it are read as
// the block's size and start. Since glibc 2.25 (Debian 12 has 2.36) the block comes from malloc
// and has no such header; one that lands 16 bytes past a page boundary (under ASan, 1 in 256 of the
// 48-byte chunks a small block takes) has ASan's own chunk header read as its range, and
// LeakSanitizer's tracer dies with SIGSEGV scanning it ("DTLS 16 at 0x45b6-0x8000056b8"), so
// without this option no process that loads OpenImageIO could be leak-checked
// (google/sanitizers#1322; LLVM 17 looks the block up in the allocator instead).
// tests/sanitize/dtls_probe.cpp puts a block at such an address on purpose: with the interceptor
// the check dies, without it the check runs.
// What is given up is nothing the check had: a block glibc takes from malloc is a heap chunk that
// LeakSanitizer tracks anyway (reached from glibc's vector of a thread's blocks), and the
// interceptor recorded no range for one that does not look like the old header either.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ZEROSET_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define ZEROSET_ASAN 1
#endif

#ifdef ZEROSET_ASAN
extern "C" const char *__asan_default_options() { return "intercept_tls_get_addr=0"; }
#endif
