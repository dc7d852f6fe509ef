// Where tests write their files: <build>/test-output/<sub>, created on first use and kept after the
// run so that a failure's images and logs can be looked at.
#pragma once

#include <filesystem>
#include <string>

namespace zs {

inline std::filesystem::path TestOutputDir(const std::string &sub) {
    std::filesystem::path d = std::filesystem::path(ZEROSET_BINARY_DIR) / "test-output" / sub;
    std::filesystem::create_directories(d);
    return d;
}

// TestOutputDir(sub) / name, emptied first: a test's own folder, fresh on every run.
inline std::filesystem::path FreshTestOutputDir(const std::string &sub, const std::string &name) {
    std::filesystem::path d = TestOutputDir(sub) / name;
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

}  // namespace zs
