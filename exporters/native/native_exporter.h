// The native scene exporter: a SceneDesc written back as the YAML that importers/native reads
// (docs/scene-format.md, "Writing native scenes"). `zeroset import scene.pov -o scene.yaml` prints
// this, so every object carries a comment naming the place it came from.
#pragma once

#include <string>

#include "core/model/scene.h"

namespace zs {

struct NativeWriteOptions {
    // Comments: the source file, each object's origin (`# from scenes/foo.pov:12:3 (name)`), and
    // notes where a named form had to be written in general terms. Comments never change meaning.
    bool comments = true;
    // Strict JSON instead of YAML: the same tree, keys and strings double-quoted, the same numbers,
    // short lists on one line and the rest indented, no comments (`comments` is ignored). Python's
    // json module and the native importer (JSON is YAML's flow style) both read it.
    bool json = false;
};

// The scene as native YAML (or JSON) text that ParseNativeScene reads back to the same scene: every
// number is the shortest decimal that parses to the same double, and writing the re-read scene
// gives the same text again (with comments: the same text apart from comment lines, whose locations
// then point into the written file). Throws SceneError for a value the format cannot hold (NaN,
// inf).
std::string WriteNativeScene(const SceneDesc &scene, const NativeWriteOptions &opt = {});

}  // namespace zs
