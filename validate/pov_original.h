// A user's original .pov written back for one of compare's geometry images, so that POV-Ray itself
// evaluates the scene's objects, macros, CSG and flags (docs/compare.md, "Three kinds of
// evidence"): every appearance block the SDL reader recorded (PovSource) is replaced by the mode's
// encoding (PovGeometryEncoding), the statements that only change the picture are removed, the
// encoding's #default goes first and its background, fogs and assumed_gamma last. Line numbers are
// kept (a replacement keeps the newlines of what it replaces; the #default shares the first line),
// so POV-Ray's messages point at the user's lines.
#pragma once

#include <filesystem>
#include <string>

#include "exporters/pov/pov_exporter.h"
#include "importers/pov/pov_importer.h"

namespace zs {

// The text of `file` with its edits applied for `g` (exposed for tests).
std::string RewriteSourceFile(const PovSourceFile &file, const PovGeometrySdl &g, bool isScene);

// Writes the scene file and every include with an edit into `dir` (an include at the name its
// #include gave it, which POV-Ray, run in `dir`, finds before the original: it searches the
// working folder first, then its library paths). Returns the scene file's path, or "" with
// *error set.
std::string WriteOriginalForGeometry(const PovSource &source, PovExportOptions::Mode mode,
                                     const DepthFog &fog, const std::filesystem::path &dir,
                                     std::string *error);

}  // namespace zs
