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

}  // namespace zs
