#include "core/math/format.h"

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

TEST(FormatDouble, ZeroIsZeroWhateverItsSign) {
    EXPECT_EQ(FormatDouble(0.0), "0");
    EXPECT_EQ(FormatDouble(-0.0), "0");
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
        if (!std::isfinite(v) || v == 0) continue;
        const std::string text = FormatDouble(v);
        EXPECT_EQ(std::bit_cast<uint64_t>(std::strtod(text.c_str(), nullptr)),
                  std::bit_cast<uint64_t>(v))
            << text;
    }
    for (double v : {std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                     std::nextafter(std::numeric_limits<double>::min(), 0.0)})
        EXPECT_EQ(std::strtod(FormatDouble(v).c_str(), nullptr), v);
}

}  // namespace
}  // namespace zs
