// The zeroset subcommands. Each Add* registers its options on the app; each returns the exit status.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

#include "core/scene/scene.h"

namespace zs::cli {

// Registers a subcommand; `run` is set to the function main() calls when it was chosen.
void AddRenderCommand(CLI::App &app, std::function<int()> &run);
void AddExportCommand(CLI::App &app, std::function<int()> &run);
void AddCompareCommand(CLI::App &app, std::function<int()> &run);
void AddBenchCommand(CLI::App &app, std::function<int()> &run);

// Loads SCENE, or the built-in showcase when the path is empty.
SceneDesc LoadSceneOrShowcase(const std::string &path);

}  // namespace zs::cli
