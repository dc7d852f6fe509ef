// The test binaries' main: GoogleTest's, then LeakSanitizer's check while every thread is idle
// (core/leak_check.h).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "core/leak_check.h"
#include "core/render/image_module.h"

int main(int argc, char **argv) {
    // The mutants (core/mutation.h) are for `zeroset compare` runs of tests/mutation only: with
    // one switched on, these tests would test the deliberate error.
    if (const char *m = std::getenv("ZEROSET_MUTANT"); m && *m) {
        std::fprintf(stderr, "ZEROSET_MUTANT=%s is set: unset it to run the unit tests\n", m);
        return 2;
    }
    testing::InitGoogleTest(&argc, argv);
    const int rc = RUN_ALL_TESTS();
    zs::WaitForImageModulePreload();
    zs::CheckLeaksNow();
    return zs::EndAfterLeakCheck(rc);
}
