// How the POV-Ray exporter writes a number.
#pragma once

#include <string>

#include "core/format.h"

namespace zs {

// FormatDouble's exact text, except that zero is "0" whatever its sign: SDL reads "-0" as the
// negation of 0, and nothing POV-Ray draws depends on the sign of a zero.
inline std::string PovNumber(double v) { return FormatDouble(v == 0 ? 0.0 : v); }

}  // namespace zs
