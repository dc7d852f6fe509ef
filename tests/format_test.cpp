#include "core/format.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>

namespace zs {
namespace {

TEST(FormatDouble, WritesTheShortestTextThatReadsBack) {
    EXPECT_EQ(FormatDouble(0.1), "0.1");
    EXPECT_EQ(FormatDouble(0.1 + 0.2), "0.30000000000000004");
    EXPECT_EQ(FormatDouble(1e300), "1e+300");
    EXPECT_EQ(FormatDouble(-2.5), "-2.5");
    EXPECT_EQ(FormatDouble(123456789), "123456789");
    EXPECT_EQ(FormatDouble(std::numeric_limits<double>::denorm_min()), "5e-324");
}

TEST(FormatDouble, ZeroKeepsItsSign) {
    EXPECT_EQ(FormatDouble(0.0), "0");
    EXPECT_EQ(FormatDouble(-0.0), "-0");
    EXPECT_TRUE(std::signbit(std::strtod(FormatDouble(-0.0).c_str(), nullptr)));
}

TEST(FormatDouble, NonFiniteValuesHaveNames) {
    EXPECT_EQ(FormatDouble(INFINITY), "inf");
    EXPECT_EQ(FormatDouble(-INFINITY), "-inf");
    EXPECT_EQ(FormatDouble(std::numeric_limits<double>::quiet_NaN()), "nan");
}

// Every finite double, from the smallest subnormal to the largest, reads back bit for bit.
TEST(FormatDouble, EveryMagnitudeRoundTrips) {
    std::mt19937_64 rng(20261224);
    for (int i = 0; i < 200000; ++i) {
        const double v = std::bit_cast<double>(rng());
        if (!std::isfinite(v)) continue;
        const std::string text = FormatDouble(v);
        EXPECT_EQ(std::bit_cast<uint64_t>(std::strtod(text.c_str(), nullptr)),
                  std::bit_cast<uint64_t>(v))
            << text;
    }
    for (double v : {std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                     std::nextafter(std::numeric_limits<double>::min(), 0.0)})
        EXPECT_EQ(std::strtod(FormatDouble(v).c_str(), nullptr), v);
}

TEST(JsonString, EscapesWhatJsonNeedsAndKeepsUtf8) {
    EXPECT_EQ(JsonString("plain"), "\"plain\"");
    EXPECT_EQ(JsonString("say \"hi\"\\"), "\"say \\\"hi\\\"\\\\\"");
    EXPECT_EQ(JsonString("a\nb\tc\rd"), "\"a\\nb\\tc\\rd\"");
    EXPECT_EQ(JsonString(std::string("\x01\x7f", 2)), "\"\\u0001\\u007f\"");
    EXPECT_EQ(JsonString("caf\xc3\xa9"), "\"caf\xc3\xa9\"");
}

TEST(StringPrintf, FormatsAnyLength) {
    EXPECT_EQ(StringPrintf("%.3g px", 0.123456), "0.123 px");
    EXPECT_EQ(StringPrintf("%s", std::string(1000, 'x').c_str()).size(), 1000u);
    EXPECT_EQ(StringPrintf("%g", INFINITY), "inf");
}

}  // namespace
}  // namespace zs
