// The one way zeroset writes a double as text, in files and in messages alike.
#pragma once

#include <string>

namespace zs {

// The shortest decimal that reads back as the same double (std::to_chars): "0.1", "1e+300",
// "0.30000000000000004". A file written with it reads back bit for bit; a message shows the value
// the program holds, not a rounding of it. Zero is "0" whatever its sign; infinities and NaN are
// "inf", "-inf" and "nan".
std::string FormatDouble(double v);

}  // namespace zs
