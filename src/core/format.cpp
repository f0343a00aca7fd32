// The one number formatter (include/cellframe/core/format.hpp).

#include "cellframe/core/format.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <system_error>

#include "cellframe/core/pose.hpp"
#include "cellframe/detail/to_chars_fixed.hpp"

namespace cellframe {

namespace detail {

std::to_chars_result to_chars_fixed(char* first, char* last, double value, int decimals) noexcept {
    // the longest fast-path result: a sign, 19 digits (below 2^63), the point and 3 decimals
    constexpr std::ptrdiff_t longest = 24;
    std::uint64_t n = 0;  // round(|value| · 10^decimals), ties to even
    if (last - first < longest || !scaled_magnitude(value, decimals, n)) {
        return std::to_chars(first, last, value, std::chars_format::fixed, decimals);
    }
    const bool negative = std::signbit(value);
    char* p = first;
    if (negative) *p++ = '-';
    // the integer part and the decimals, with constant divisors (multiplications, not divisions)
    const auto digit = [](std::uint64_t d) { return static_cast<char>('0' + d); };
    switch (decimals) {
        case 0: p = std::to_chars(p, last, n).ptr; break;
        case 1:
            p = std::to_chars(p, last, n / 10).ptr;
            p[0] = '.';
            p[1] = digit(n % 10);
            p += 2;
            break;
        case 2:
            p = std::to_chars(p, last, n / 100).ptr;
            p[0] = '.';
            p[1] = digit(n / 10 % 10);
            p[2] = digit(n % 10);
            p += 3;
            break;
        default:
            p = std::to_chars(p, last, n / 1000).ptr;
            p[0] = '.';
            p[1] = digit(n / 100 % 10);
            p[2] = digit(n / 10 % 10);
            p[3] = digit(n % 10);
            p += 4;
            break;
    }
    return {p, std::errc()};
}

}  // namespace detail

char* format_number_to(char* first, double value, int decimals) noexcept {
    const auto copy = [first](std::string_view text) {
        std::copy(text.begin(), text.end(), first);
        return first + text.size();
    };
    if (std::isnan(value)) return copy("NaN");
    if (std::isinf(value)) return copy(value > 0.0 ? "infinity" : "-infinity");
    char* const last = first + format_number_max_chars;
    if (std::abs(value) >= 1e15) {
        // far beyond any accepted value (tol::max_length_mm): the shortest exact exponent form
        return std::to_chars(first, last, value, std::chars_format::scientific).ptr;
    }
    decimals = std::clamp(decimals, 0, 17);
    // to_chars(fixed, decimals) is printf("%.*f") in the "C" locale, correctly rounded from the
    // exact binary value, whatever the program's global locale (snprintf would write "2,500"
    // under a German LC_NUMERIC). Below 1e15 with 17 decimals: at most 16 + 1 + 17 + sign characters.
    char* const end = detail::to_chars_fixed(first, last, value, decimals).ptr;
    // a value that rounds to zero ("-0.000") is written without its sign
    if (*first == '-' && std::all_of(first + 1, end, [](char c) { return c == '0' || c == '.'; })) {
        std::copy(first + 1, end, first);
        return end - 1;
    }
    return end;
}

std::string format_number(double value, int decimals) {
    char buffer[format_number_max_chars];
    return std::string(buffer, format_number_to(buffer, value, decimals));
}

std::string format_vector(const Eigen::Vector3d& v, int decimals) {
    return "(" + format_number(v.x(), decimals) + ", " + format_number(v.y(), decimals) + ", " +
           format_number(v.z(), decimals) + ")";
}

std::string format_xyzwpr(const Xyzwpr& v, int decimals) {
    return "X " + format_number(v.x, decimals) + " Y " + format_number(v.y, decimals) + " Z " +
           format_number(v.z, decimals) + " W " + format_number(v.w, decimals) + " P " + format_number(v.p, decimals) +
           " R " + format_number(v.r, decimals);
}

std::ostream& operator<<(std::ostream& os, const Xyzwpr& v) { return os << format_xyzwpr(v); }

std::ostream& operator<<(std::ostream& os, const Pose& T) { return os << format_xyzwpr(T.xyzwpr()); }

}  // namespace cellframe
