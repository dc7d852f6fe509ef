// Helpers shared by the POV-Ray SDL importer tests (pov_*_test.cpp).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <variant>

#include "importers/pov/pov_importer.h"
#include "tests/povray_available.h"

namespace zs::povtest {

namespace fs = std::filesystem;

// Imports `text` as "test.pov" (in the current folder for #include).
inline PovImportResult Import(const std::string &text, PovImportOptions opt = {},
                              const std::string &name = "test.pov") {
    if (!opt.debugOut) opt.debugOut = [](const std::string &) {};
    return ParsePovScene(text, name, opt);
}

// A scene needs an object (Validate); appended to texts that only compute.
inline constexpr const char *kOneObject = "\nsphere { 0, 1 }\n";

// The #debug (and #warning) text the scene prints (a sphere is appended to the text).
inline std::string Debug(const std::string &text, PovImportOptions opt = {}) {
    std::string out;
    opt.debugOut = [&out](const std::string &s) { out += s; };
    ParsePovScene(text + kOneObject, "test.pov", opt);
    return out;
}

// The SceneError's what() for `text`, or "" (and a test failure) if it imports.
inline std::string ErrorOf(const std::string &text, PovImportOptions opt = {},
                           const std::string &name = "test.pov") {
    try {
        Import(text, opt, name);
    } catch (const SceneError &e) {
        return e.what();
    }
    ADD_FAILURE() << "expected a SceneError for:\n" << text;
    return "";
}

// A fresh folder under /tmp (POV-Ray's I/O restrictions allow it), removed at destruction
// unless ZS_KEEP_POV_FILES is set.
struct TempDir {
    fs::path path;
    explicit TempDir(const std::string &tag) {
        static int n = 0;
        path = fs::temp_directory_path() /
               ("zs_povimp_" + tag + "_" + std::to_string(getpid()) + "_" + std::to_string(++n));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        if (!std::getenv("ZS_KEEP_POV_FILES")) fs::remove_all(path, ec);
    }
    std::string Write(const std::string &rel, const std::string &text) const {
        fs::path p = path / rel;
        fs::create_directories(p.parent_path());
        std::ofstream(p) << text;
        return p.string();
    }
};

using testing_util::HavePovray;

template <class T>
const T &ShapeAs(const ObjectDesc &o) {
    if (!std::holds_alternative<T>(o.shape)) {
        ADD_FAILURE() << "object at " << o.loc.ToString() << " holds shape index "
                      << o.shape.index();
        static const T empty{};
        return empty;
    }
    return std::get<T>(o.shape);
}

}  // namespace zs::povtest
