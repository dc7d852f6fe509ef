// The test binaries' main: GoogleTest's, then LeakSanitizer's check while every thread is idle
// (core/leak_check.h).
#include <gtest/gtest.h>

#include "core/leak_check.h"

int main(int argc, char **argv) {
    testing::InitGoogleTest(&argc, argv);
    const int rc = RUN_ALL_TESTS();
    zs::CheckLeaksNow();
    return rc;
}
