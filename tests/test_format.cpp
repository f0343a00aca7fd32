// Tests of core/format.hpp, the one number formatter: rounding, no "-0.000" at any number of
// decimals, non-finite values, large values, the decimals clamp, and the pendant print of poses
// (unchanged from the formatter it replaced); detail::to_chars_fixed, its fast path, against
// std::to_chars.
#include "cellframe_test.hpp"

#include <cellframe/core/format.hpp>
#include <cellframe/core/pose.hpp>
#include <cellframe/core/tolerances.hpp>
#include <cellframe/detail/to_chars_fixed.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iomanip>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

using namespace cellframe;

namespace {

// The pendant formatter cellframe had before format_number (detail::pendant_number, 0.1.x):
// values below tol::print_zero printed as 0, then fixed with 3 decimals.
std::string old_pendant_number(double v) {
    if (std::abs(v) < tol::print_zero) v = 0.0;
    std::ostringstream os;
    os << std::fixed << std::setprecision(3) << v;
    return os.str();
}

std::string old_pendant_print(const Xyzwpr& v) {
    return "X " + old_pendant_number(v.x) + " Y " + old_pendant_number(v.y) + " Z " + old_pendant_number(v.z) + " W " +
           old_pendant_number(v.w) + " P " + old_pendant_number(v.p) + " R " + old_pendant_number(v.r);
}

}  // namespace

TEST(FormatNumber, RoundsToNearestWithTheGivenDecimals) {
    EXPECT_EQ(format_number(2.5), "2.500");
    EXPECT_EQ(format_number(1234.5678), "1234.568");
    EXPECT_EQ(format_number(-20.5), "-20.500");
    EXPECT_EQ(format_number(0.0005), "0.001");  // 0.0005 is stored a little above 5e-4
    EXPECT_EQ(format_number(-0.0005), "-0.001");
    EXPECT_EQ(format_number(2.675, 2), "2.67");  // 2.675 is stored a little below: rounding is of the stored value
    EXPECT_EQ(format_number(0.125, 2), "0.12");  // an exact tie goes to even, as printf does
    EXPECT_EQ(format_number(1.0 / 3.0, 6), "0.333333");
    EXPECT_EQ(format_number(-1.5, 0), "-2");
    EXPECT_EQ(format_number(99.9996), "100.000");
    EXPECT_EQ(format_number(42.0, 0), "42");
    EXPECT_EQ(format_number(0.1, 17), "0.10000000000000001");
}

TEST(FormatNumber, NeverANegativeZeroAtAnyDecimals) {
    EXPECT_EQ(format_number(-0.0), "0.000");
    EXPECT_EQ(format_number(-0.0004), "0.000");
    EXPECT_EQ(format_number(-0.0004, 4), "-0.0004");
    EXPECT_EQ(format_number(-0.4, 0), "0");
    EXPECT_EQ(format_number(-0.5, 0), "0");  // a tie rounds to even: zero, so no sign
    EXPECT_EQ(format_number(-1e-300, 17), "0.00000000000000000");
    for (int d = 0; d <= 17; ++d) {
        const double half_step = 0.5 * std::pow(10.0, -d);
        for (const double v :
             {-0.0, -1e-300, -std::numeric_limits<double>::denorm_min(), -0.49 * half_step * 2.0, -0.999 * half_step}) {
            const std::string s = format_number(v, d);
            EXPECT_NE(s.front(), '-') << v << " with " << d << " decimals gave " << s;
            EXPECT_EQ(std::stod(s), 0.0) << s;
        }
        // just beyond half a step the value is not zero and keeps its sign
        const std::string s = format_number(-1.01 * half_step, d);
        EXPECT_EQ(s.front(), '-') << d << ": " << s;
    }
    std::mt19937_64 rng(cellframe::testing::default_seed);
    std::uniform_real_distribution<double> tiny(-1e-3, 1e-3);
    for (int i = 0; i < 100000; ++i) {
        const double v = tiny(rng);
        const std::string s = format_number(v);
        ASSERT_NE(s, "-0.000") << v;
        ASSERT_EQ(s.size(), v < -0.0005 ? 6u : 5u) << v << " " << s;
    }
}

TEST(FormatNumber, NonFiniteValues) {
    EXPECT_EQ(format_number(std::numeric_limits<double>::quiet_NaN()), "NaN");
    EXPECT_EQ(format_number(-std::numeric_limits<double>::quiet_NaN()), "NaN");
    EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "infinity");
    EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity(), 6), "-infinity");
}

TEST(FormatNumber, LargeValuesInFullBelow1e15AndInExponentFormAbove) {
    EXPECT_EQ(format_number(-123456789012.5, 1), "-123456789012.5");
    EXPECT_EQ(format_number(999999999999999.875, 3), "999999999999999.875");
    EXPECT_EQ(format_number(1e6), "1000000.000");
    // from 1e15 on (far beyond tol::max_length_mm): the shortest exact exponent form, never
    // hundreds of digits
    EXPECT_EQ(format_number(1e15), "1e+15");
    EXPECT_EQ(format_number(1e20), "1e+20");
    EXPECT_EQ(format_number(-1.7e308, 17), "-1.7e+308");
    EXPECT_EQ(format_number(std::numeric_limits<double>::max(), 17), "1.7976931348623157e+308");
    EXPECT_EQ(format_number(std::numeric_limits<double>::lowest()), "-1.7976931348623157e+308");
    EXPECT_EQ(std::stod(format_number(123456789e10)), 123456789e10);
}

TEST(FormatNumber, DecimalsAreClampedTo0Through17) {
    EXPECT_EQ(format_number(2.5, -3), format_number(2.5, 0));
    EXPECT_EQ(format_number(1.0 / 3.0, 40), format_number(1.0 / 3.0, 17));
    EXPECT_EQ(format_number(1.0 / 3.0, 40), "0.33333333333333331");
}

TEST(FormatNumber, VectorAndXyzwpr) {
    EXPECT_EQ(format_vector(Eigen::Vector3d(1.0, -0.0001, 2.5)), "(1.000, 0.000, 2.500)");
    EXPECT_EQ(format_vector(Eigen::Vector3d(1.0, -0.0001, 2.5), 4), "(1.0000, -0.0001, 2.5000)");
    EXPECT_EQ(format_xyzwpr({100, -20.5, 300, 180, 0, 90}), "X 100.000 Y -20.500 Z 300.000 W 180.000 P 0.000 R 90.000");
    EXPECT_EQ(format_xyzwpr({1.25, 0, 0, 0, 0, -0.05}, 1), "X 1.2 Y 0.0 Z 0.0 W 0.0 P 0.0 R -0.1");
}

TEST(FormatNumber, PendantPrintOfPosesIsUnchanged) {
    std::ostringstream os;
    os << Pose::from_xyzwpr({1234.5678, -0.0001, 20, -180, 0, 90});
    EXPECT_EQ(os.str(), "X 1234.568 Y 0.000 Z 20.000 W 180.000 P 0.000 R 90.000");
    // format_number(v, 3) is the old pendant formatter for every value, including the ones at
    // and around ±tol::print_zero, where the old one printed 0 and the new one rounds to zero
    const double edge[] = {0.0,    -0.0,    5e-4,   -5e-4,   4.999999e-4, -4.999999e-4, 5.000001e-4, -5.000001e-4,
                           0.0015, -0.0015, 2.0005, -2.0005, 1e-13,       -1e-13,       179.9995,    -179.9995};
    for (const double v : edge) EXPECT_EQ(format_number(v), old_pendant_number(v)) << v;
    std::mt19937_64 rng(cellframe::testing::default_seed + 1);
    std::uniform_real_distribution<double> mm(-3000.0, 3000.0), small(-0.01, 0.01);
    for (int i = 0; i < 100000; ++i) {
        const double v = i % 2 ? mm(rng) : small(rng);
        ASSERT_EQ(format_number(v), old_pendant_number(v)) << v;
    }
    for (int i = 0; i < 10000; ++i) {
        const Xyzwpr v = cellframe::testing::random_xyzwpr(rng);
        const Pose T = Pose::from_xyzwpr(v);
        std::ostringstream p, x;
        p << T;
        x << T.xyzwpr();
        ASSERT_EQ(p.str(), old_pendant_print(T.xyzwpr())) << i;
        ASSERT_EQ(x.str(), p.str()) << i;
        ASSERT_EQ(format_xyzwpr(T.xyzwpr()), p.str()) << i;
    }
}

TEST(FormatNumber, IntoABufferTheSameCharactersWithinTheLimit) {
    // format_number_to writes what format_number returns and never touches more than
    // format_number_max_chars characters: the longest cases first (a sign, 15 digits, 17 decimals)
    std::vector<double> values = {-999999999999999.875,
                                  999999999999999.875,
                                  -999999999999999.9,
                                  -1e15,
                                  std::numeric_limits<double>::lowest(),
                                  -std::numeric_limits<double>::denorm_min(),
                                  -0.0,
                                  -0.0004,
                                  std::numeric_limits<double>::quiet_NaN(),
                                  -std::numeric_limits<double>::infinity()};
    std::mt19937_64 rng(cellframe::testing::default_seed + 3);
    std::uniform_int_distribution<std::uint64_t> any_bits;
    std::uniform_real_distribution<double> mm(-5000.0, 5000.0);
    for (int i = 0; i < 20000; ++i) values.push_back(i % 2 ? mm(rng) : std::bit_cast<double>(any_bits(rng)));
    for (const double v : values) {
        for (int d = -1; d <= 18; ++d) {
            char buf[format_number_max_chars + 8];
            std::fill(std::begin(buf), std::end(buf), '#');
            char* end = format_number_to(buf, v, d);
            ASSERT_LE(end - buf, static_cast<std::ptrdiff_t>(format_number_max_chars)) << v << " " << d;
            ASSERT_EQ(std::string(buf, end), format_number(v, d)) << std::hexfloat << v << " " << d;
            ASSERT_TRUE(std::all_of(buf + format_number_max_chars, std::end(buf), [](char c) { return c == '#'; }))
                << v << " " << d;
        }
    }
    char buf[format_number_max_chars];
    EXPECT_EQ(std::string(buf, format_number_to(buf, -999999999999999.875, 17)), "-999999999999999.87500000000000000");
    EXPECT_EQ(std::string(buf, format_number_to(buf, -0.0004)), "0.000");
}

// ---- detail::to_chars_fixed: the characters of std::to_chars(fixed, decimals), faster ------------

namespace {

std::string fixed_by_std(double v, int d) {
    char buf[400];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, d);
    return std::string(buf, r.ptr);
}

std::string fixed_by_detail(double v, int d) {
    char buf[400];
    const auto r = detail::to_chars_fixed(buf, buf + sizeof buf, v, d);
    EXPECT_EQ(r.ec, std::errc()) << v;
    return std::string(buf, r.ptr);
}

}  // namespace

TEST(ToCharsFixed, SameCharactersAsStdToCharsOverSeededValues) {
    std::mt19937_64 rng(cellframe::testing::default_seed + 2);
    std::uniform_real_distribution<double> mm(-5000.0, 5000.0), unit(-1.0, 1.0);
    std::uniform_int_distribution<int> exponent(-80, 80), decimals(0, 3);
    std::uniform_int_distribution<std::uint64_t> any_bits;
    for (int i = 0; i < 1000000; ++i) {
        const int d = decimals(rng);
        double v = 0.0;
        switch (i % 4) {
            case 0: v = mm(rng); break;                                // robot coordinates
            case 1: v = std::ldexp(unit(rng), exponent(rng)); break;   // every magnitude
            case 2: v = std::bit_cast<double>(any_bits(rng)); break;   // any bit pattern (NaN, inf too)
            case 3: v = std::round(mm(rng) * 2000.0) / 2000.0; break;  // near the ties of 3 decimals
        }
        ASSERT_EQ(fixed_by_detail(v, d), fixed_by_std(v, d))
            << std::hexfloat << v << " with " << d << " decimals, case " << i;
    }
}

TEST(ToCharsFixed, ExactTiesSignedZerosSubnormalsAndTheLimitsOfTheFastPath) {
    const double min_sub = std::numeric_limits<double>::denorm_min();
    std::vector<double> values = {0.0,
                                  -0.0,
                                  min_sub,
                                  -min_sub,
                                  std::numeric_limits<double>::min(),
                                  0.5,
                                  -0.5,
                                  1.5,
                                  2.5,
                                  0.125,
                                  0.0625,
                                  -0.0625,
                                  0.0005,
                                  2.675,
                                  179.9995,
                                  -179.9995,
                                  99.9996,
                                  1e15,
                                  9.2e15,
                                  std::numeric_limits<double>::max(),
                                  std::numeric_limits<double>::lowest(),
                                  std::numeric_limits<double>::infinity(),
                                  -std::numeric_limits<double>::infinity(),
                                  std::numeric_limits<double>::quiet_NaN()};
    // exact binary ties of every decimal count: k/2 · 10^-d for odd k when representable, e.g. 0.0625
    for (int k = 1; k < 4000; k += 2) {
        for (int shift = 1; shift <= 12; ++shift) values.push_back(std::ldexp(static_cast<double>(k), -shift));
    }
    // around 2^63 / 10^d, where the fast path hands over to std::to_chars
    for (int d = 0; d <= 3; ++d) {
        const double limit = std::ldexp(1.0, 63) / std::pow(10.0, d);
        for (int s = -3; s <= 3; ++s) {
            double v = limit;
            for (int j = 0; j < std::abs(s); ++j) v = std::nextafter(v, s < 0 ? 0.0 : 1e300);
            values.push_back(v);
            values.push_back(-v);
        }
    }
    for (const double v : values) {
        for (int d = -1; d <= 5; ++d) {
            ASSERT_EQ(fixed_by_detail(v, d), fixed_by_std(v, d)) << std::hexfloat << v << " with " << d << " decimals";
        }
    }
    // a buffer too short: the same error as std::to_chars
    char small[4];
    const auto r = detail::to_chars_fixed(small, small + sizeof small, 12345.678, 3);
    EXPECT_EQ(r.ec, std::errc::value_too_large);
}
