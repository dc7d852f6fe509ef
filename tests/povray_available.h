// Whether a `povray` executable is on PATH: tests that run POV-Ray skip (with the reason) without
// it.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace zs::testing_util {

inline bool HavePovray() {
    static const bool have = [] {
        const char *path = std::getenv("PATH");
        if (!path) return false;
        const std::string p = path;
        size_t start = 0;
        while (start <= p.size()) {
            size_t end = p.find(':', start);
            if (end == std::string::npos) end = p.size();
            std::filesystem::path cand =
                std::filesystem::path(p.substr(start, end - start)) / "povray";
            if (access(cand.c_str(), X_OK) == 0) return true;
            start = end + 1;
        }
        return false;
    }();
    return have;
}

}  // namespace zs::testing_util
