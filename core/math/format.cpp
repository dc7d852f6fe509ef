#include "core/math/format.h"

#include <charconv>

namespace zs {

std::string FormatDouble(double v) {
    if (v == 0) return "0";
    char buf[32];  // the longest shortest form, "-2.2250738585072014e-308", is 24 characters
    const std::to_chars_result res = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, res.ptr);
}

}  // namespace zs
