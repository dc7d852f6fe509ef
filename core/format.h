// How zeroset writes values as text, in files and in messages alike: one formatter for numbers,
// one escaper for JSON strings, one printf for tables at a chosen precision.
#pragma once

#include <string>

namespace zs {

// The shortest decimal that reads back as the same double (std::to_chars): "0.1", "1e+300",
// "0.30000000000000004", "-0". A file written with it reads back bit for bit, the sign of zero
// included; a message shows the value the program holds, not a rounding of it. Infinities and
// NaN are "inf", "-inf" and "nan".
std::string FormatDouble(double v);

// `s` as a JSON string literal, quotes included: '"' and '\\' escaped, newline, tab and carriage
// return as \n, \t, \r, every other control character (and DEL) as \u00XX. Bytes from 0x80 up
// pass through, so UTF-8 text stays UTF-8.
std::string JsonString(const std::string &s);

// printf into a std::string, for tables and reports that round on purpose ("%.3g").
std::string StringPrintf(const char *format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace zs
