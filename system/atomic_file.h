// Writing a file so that a reader never sees part of it: the engines' result files, summaries and
// Slurm scripts (images have their own writers, core/render/image_io.h).
#pragma once

#include <string>

namespace zs {

// Writes `text` to `path` through a temporary file in the same folder, renamed when complete;
// `executable` also sets the execute bits (a script). "" or the error, leaving no file behind.
std::string WriteFileAtomically(const std::string &path, const std::string &text,
                                bool executable = false);

}  // namespace zs
