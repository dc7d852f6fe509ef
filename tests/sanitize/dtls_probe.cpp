// LeakSanitizer and a dynamic TLS block 16 bytes past a page boundary (core/sanitizer_options.cpp).
//   dtls_probe MODULE     (MODULE: libzs_dtls_module.so, from dtls_module.cpp)
// It loads MODULE with dlopen, allocates 32-byte blocks until the allocator's next one would start
// 16 bytes past a page, and then touches MODULE's thread_local block, which glibc allocates next
// and so at that address. It keeps the only pointer to a heap block in that TLS block and runs the
// leak check, then drops the pointer and runs it again: exit 0 when the block was placed as
// intended, the first check ran and found no leak, and the second found the dropped block. With
// ASAN_OPTIONS=intercept_tls_get_addr=1, LLVM 16's runtime reads the words before the block as a
// range, and the first check dies instead.
#include <dlfcn.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

extern "C" int __lsan_do_recoverable_leak_check(void) __attribute__((weak));

namespace {

// Out of line, so that the pointer it stores is in no register or stack slot of main's.
[[gnu::noinline]] void KeepOnlyInTls(void **block) { block[0] = std::malloc(24); }
[[gnu::noinline]] void ScrubStack() {
    volatile char junk[4096];
    for (int i = 0; i < 4096; ++i) junk[i] = 0;
}

}  // namespace

int main(int argc, char **argv) {
    if (argc != 2 || !__lsan_do_recoverable_leak_check) {
        std::fprintf(stderr, "usage: dtls_probe MODULE (in the sanitizer build)\n");
        return 2;
    }
    void *module = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!module) {
        std::fprintf(stderr, "dtls_probe: %s\n", dlerror());
        return 2;
    }
    auto block = reinterpret_cast<void **(*)()>(dlsym(module, "ZsDtlsBlock"));
    if (!block) return 2;

    // The allocator hands out a size class's chunks at a fixed stride (48 bytes for 32 under
    // ASan); predict the next from the last two. Nothing else allocates on this thread in between.
    std::vector<void *> taken;
    taken.reserve(1 << 16);
    std::uintptr_t next = 0;
    for (std::uintptr_t prev = 0; taken.size() < taken.capacity();) {
        const auto at = reinterpret_cast<std::uintptr_t>(std::malloc(32));
        taken.push_back(reinterpret_cast<void *>(at));
        if (prev != 0 && (next = 2 * at - prev) % 4096 == 16) break;
        prev = at;
        next = 0;
    }
    void **tls = block();  // glibc allocates this thread's block of the module now
    const bool placed = next != 0 && reinterpret_cast<std::uintptr_t>(tls) == next;
    std::printf("dtls_probe: the module's TLS block is at %p, %s\n", static_cast<void *>(tls),
                placed ? "16 bytes past a page boundary as arranged" : "not where it was arranged");
    std::fflush(stdout);  // before a check that may die
    KeepOnlyInTls(tls);
    ScrubStack();
    const int kept = __lsan_do_recoverable_leak_check();
    std::printf("dtls_probe: the leak check ran and found %s\n",
                kept ? "a leak (the block kept in TLS was not found)" : "no leak");
    // The control: with the pointer dropped, the same check reports that block.
    tls[0] = nullptr;
    ScrubStack();
    std::printf("dtls_probe: the pointer dropped, a leak is expected now:\n");
    std::fflush(stdout);
    const int lost = __lsan_do_recoverable_leak_check();
    std::printf("dtls_probe: %s\n", lost ? "reported" : "NOT reported: the check is blind");
    std::fflush(stdout);
    for (void *p : taken) std::free(p);
    // _Exit: past LeakSanitizer's own check at exit, which would report the dropped block again.
    std::_Exit(placed && !kept && lost ? 0 : 1);
}
