// The `zeroset bench solvers --input` file format: accepted lines, and errors with their line.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "validate/bench.h"

namespace zs {
namespace {

std::string WriteTemp(const std::string &name, const std::string &text) {
    std::string path = (std::filesystem::temp_directory_path() / name).string();
    std::ofstream(path) << text;
    return path;
}

TEST(BenchInput, ReadsTheDocumentedExample) {
    bench::PolySet set;
    std::string err;
    ASSERT_TRUE(
        bench::ReadPolyFile(ZEROSET_SOURCE_DIR "/tests/hardcases/bench_input.txt", &set, &err))
        << err;
    ASSERT_EQ(set.cases.size(), 3u);
    EXPECT_EQ(set.cases[0].tMin, 0);
    EXPECT_EQ(set.cases[0].tMax, 1);
    ASSERT_EQ(set.cases[0].coef.size(), 4u);
    EXPECT_EQ(set.cases[0].coef[0], -0.09375);
    EXPECT_EQ(set.cases[0].coef[3], 1);
    EXPECT_EQ(set.cases[2].tMax, 2.51);
    EXPECT_EQ(set.cases[2].coef.size(), 5u);
}

TEST(BenchInput, ReportsBadLines) {
    struct Bad {
        const char *text, *expect;
    };
    for (Bad b : {Bad{"0 1 1 2\n0 1 x 2\n", ":2: not a number: 'x'"},
                  Bad{"# only\n0 1 1\n", ":2: expected tMin tMax"},
                  Bad{"1 0 1 2\n", ":1: tMin > tMax"}, Bad{"# nothing\n\n", "no polynomials"}}) {
        std::string path = WriteTemp("zeroset_bench_input_bad.txt", b.text);
        bench::PolySet set;
        std::string err;
        EXPECT_FALSE(bench::ReadPolyFile(path, &set, &err)) << b.text;
        EXPECT_NE(err.find(b.expect), std::string::npos) << err;
        std::filesystem::remove(path);
    }
}

}  // namespace
}  // namespace zs
