#pragma once
/// \file detail/atan2.hpp
/// A faster atan2 for the inner loop of closed-form inverse kinematics (19 calls per pose; glibc's
/// atan2, accurate to < 1 ulp, took ~60 % of the time there). Accuracy: within 3 ulp of
/// std::atan2 (so within 4 ulp of the exact value) for every finite input —
/// tests/test_detail_atan2.cpp checks it over millions of seeded inputs; 4 ulp of an angle ≤ π is
/// ≤ 1.8e-15 rad, far below the 1e-9° the kinematics promise. (0, 0), infinities, NaN and extreme
/// magnitudes go to std::atan2; signed zeros on the fast path keep their sign (copysign), so every
/// special case (±0, ±π, ±π/2) is exactly std::atan2's. The NaN guard relies on IEEE comparisons:
/// compiled with -ffinite-math-only / -ffast-math a NaN input is undefined behaviour here, as it
/// is for the rest of the library under those flags.
///
/// Method (written for this project): reduce to t = min(|x|,|y|) / max(|x|,|y|) ∈ [0, 1]; take the
/// nearest c = k/16; atan t = atan c + atan r with r = (t − c)/(1 + t·c), |r| ≤ 1/32 (the
/// tangent subtraction formula); atan r by its Taylor series to r¹¹ (the first omitted term is
/// below 2⁻⁵⁷ of r); then undo the octant: π/2 − a when |y| > |x|, π − a when x < 0, sign of y.
/// The table holds atan(k/16) rounded to double (computed with 200-bit arithmetic).

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

namespace cellframe::detail {

inline constexpr std::array<double, 17> atan_of_sixteenths{0.0,
                                                           0.06241880999595735,
                                                           0.12435499454676144,
                                                           0.18534794999569476,
                                                           0.24497866312686414,
                                                           0.3028848683749714,
                                                           0.35877067027057225,
                                                           0.4124104415973873,
                                                           0.4636476090008061,
                                                           0.5123894603107377,
                                                           0.5585993153435624,
                                                           0.6022873461349642,
                                                           0.6435011087932844,
                                                           0.6823165548747481,
                                                           0.7188299996216245,
                                                           0.7531512809621944,
                                                           0.7853981633974483};

/// `yes` where the mask is all ones, `no` where it is zero: a selection without a branch.
[[nodiscard]] inline double select_bits(std::uint64_t mask, double yes, double no) noexcept {
    return std::bit_cast<double>((std::bit_cast<std::uint64_t>(yes) & mask) |
                                 (std::bit_cast<std::uint64_t>(no) & ~mask));
}

/// atan2(y, x) in [−π, π], within 3 ulp; special and extreme inputs exactly as std::atan2.
[[nodiscard]] inline double atan2_fast(double y, double x) noexcept {
    // Branch-free except for the rare slow path: IK feeds it angles of every octant at random, and
    // a mispredicted branch (~15 cycles) costs more than the whole polynomial.
    const double ax = std::abs(x), ay = std::abs(y);
    const bool swap = ay > ax;  // false for NaN: then num = ay and den = ax, and the guard sees it
    const std::uint64_t m1 = std::uint64_t{0} - static_cast<std::uint64_t>(swap);
    const double num = select_bits(m1, ax, ay);
    const double den = select_bits(m1, ay, ax);
    // den == 0 (both zero), NaN in either argument (num <= den is false then), infinities and
    // magnitudes where t or 1 + t·c could leave the normal range: the library function. (A NaN
    // reaching the table index would be undefined behaviour.)
    if (!(den > 1e-300 && den < 1e300 && num <= den)) return std::atan2(y, x);
    const double t = num / den;                      // [0, 1]
    const int k = static_cast<int>(t * 16.0 + 0.5);  // 0..16
    const double c = k * (1.0 / 16.0);               // exact
    const double r = (t - c) / (1.0 + t * c);        // |r| ≤ 1/32 (+ rounding); t − c is exact
    const double z = r * r;
    const double poly = z * (-1.0 / 3 + z * (1.0 / 5 + z * (-1.0 / 7 + z * (1.0 / 9 + z * (-1.0 / 11)))));
    double a = atan_of_sixteenths[static_cast<unsigned>(k)] + (r + r * poly);
    constexpr double half_pi_hi = 1.5707963267948966, half_pi_lo = 6.123233995736766e-17;
    constexpr double pi_hi = 3.141592653589793, pi_lo = 1.2246467991473532e-16;
    // a → (π/2 − a) when swapped, then → (π − a) when x < 0, as selections of constants: the same
    // operations (and results) as the branches, since 0 + 1·a + 0 is a exactly.
    // (Bit masks, not ?: or std::min, which the compiler turns back into branches.)
    a = (select_bits(m1, half_pi_hi, 0.0) + select_bits(m1, -1.0, 1.0) * a) + select_bits(m1, half_pi_lo, 0.0);
    const std::uint64_t m2 = std::uint64_t{0} - static_cast<std::uint64_t>(x < 0.0);
    a = (select_bits(m2, pi_hi, 0.0) + select_bits(m2, -1.0, 1.0) * a) + select_bits(m2, pi_lo, 0.0);
    return std::copysign(a, y);
}

}  // namespace cellframe::detail
