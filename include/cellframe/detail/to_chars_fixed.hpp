#pragma once
/// \file detail/to_chars_fixed.hpp
/// std::to_chars(first, last, value, std::chars_format::fixed, decimals), the same characters,
/// faster for the numbers of robot programs. libstdc++'s fixed-precision to_chars (Ryu printf)
/// cost ~700 instructions per value, a quarter of `cellframe ls shift` on a 100,000-point
/// program, where the writer and the report print six values per point. For 0 to 3 decimals and
/// |value| · 10^decimals < 2^63 the rounding is done in integers, exactly: value = m · 2^e (m
/// the 53-bit significand), so value · 10^d = m · 10^d · 2^e with m · 10^d < 2^63; a shift by −e
/// gives the quotient and the remainder, rounded to nearest with ties to even (as printf and
/// to_chars round the stored binary value). Anything else — more decimals, larger magnitudes,
/// NaN, infinities, a buffer shorter than 24 characters — goes to std::to_chars.
/// tests/test_format.cpp compares the two over millions of seeded values, exact ties, signed
/// zeros, subnormals and the limits of the fast path.

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace cellframe::detail {

/// The digits to_chars_fixed writes, as an integer: round(|value| · 10^decimals), exactly, to
/// nearest with ties to even (so that the fixed text of `value` is its sign, n / 10^decimals, the
/// point and the last `decimals` digits of n). False, and `n` untouched, where the fast path does
/// not apply: decimals outside 0..3, NaN, infinities, |value| · 10^decimals ≥ 2^63. Inline: the
/// .LS writer and its "prints the same" test call it for every value of every edited point.
[[nodiscard]] inline bool scaled_magnitude(double value, int decimals, std::uint64_t& n) noexcept {
    if (decimals < 0 || decimals > 3 || !std::isfinite(value)) return false;
    const auto bits = std::bit_cast<std::uint64_t>(value);
    const auto biased = static_cast<int>((bits >> 52) & 0x7FF);
    std::uint64_t m = bits & ((std::uint64_t{1} << 52) - 1);
    int e = -1074;  // a subnormal (or zero): m · 2^-1074
    if (biased != 0) {
        m |= std::uint64_t{1} << 52;
        e = biased - 1075;
    }
    static constexpr std::array<std::uint64_t, 4> pow10{1, 10, 100, 1000};
    const std::uint64_t scaled = m * pow10[static_cast<std::size_t>(decimals)];  // < 2^53 · 2^10: exact
    if (e >= 0) {
        if (e >= 63 || scaled >= (std::uint64_t{1} << (63 - e))) return false;
        n = scaled << e;
    } else if (-e < 64) {
        const int k = -e;
        const std::uint64_t q = scaled >> k;
        const std::uint64_t r = scaled & ((std::uint64_t{1} << k) - 1);
        const std::uint64_t half = std::uint64_t{1} << (k - 1);
        n = q + ((r > half || (r == half && (q & 1) != 0)) ? 1 : 0);
    } else {
        n = 0;  // |value| · 10^decimals < 2^63 · 2^-64: below one half
    }
    return true;
}

/// What std::to_chars(first, last, value, std::chars_format::fixed, decimals) writes and returns.
[[nodiscard]] std::to_chars_result to_chars_fixed(char* first, char* last, double value, int decimals) noexcept;

}  // namespace cellframe::detail
