// .LS writing (include/cellframe/fanuc/ls.hpp): to_ls_text (unchanged groups from their original
// bytes, changed ones regenerated in the controller's layout), write_ls (atomic: checks of the
// target, temporary file with the target's mode and owner, fsync, rename or link without replace,
// fsync of the directory; docs/cli.md "Write protocol") and the /POS number format.

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "cellframe/core/error.hpp"
#include "cellframe/core/tolerances.hpp"
#include "cellframe/detail/to_chars_fixed.hpp"
#include "cellframe/fanuc/ls.hpp"
#include "cellframe/frames/point.hpp"
#include "ls_internal.hpp"

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>
#define CELLFRAME_HAVE_FSYNC 1
#define CELLFRAME_HAVE_PIDS 1
#define CELLFRAME_HAVE_POSIX_FILES 1  // open/fstat/fchown/fchmod/faccessat, fsync of a directory
#endif

namespace cellframe::fanuc {
namespace {

// ---- numbers ---------------------------------------------------------------------------------

[[noreturn]] [[gnu::cold]] [[gnu::noinline]] void fail_value(double v) {
    if (!std::isfinite(v)) {
        detail::fail(ErrorCode::NonFinite, "a /POS value is ", v, ": every value written must be a finite number");
    }
    detail::fail(ErrorCode::OutOfRange, "a /POS value is ", v,
                 ", beyond the plausibility limit of ±1e+06 mm or deg (tol::max_length_mm, tol::max_angle_deg): "
                 "no controller holds such a value; check the edit that produced it");
}

/// The checks of every value written: finite and within ±1e6 (Error(NonFinite), Error(OutOfRange)).
inline void check_value(double v) {
    // /POS values are mm (X, Y, Z, linear axes) or degrees (W, P, R, rotary axes), both limited to
    // ±1e6: a controller never holds more, and the text stays short (at most "-1000000.000")
    static_assert(tol::max_length_mm == 1e6 && tol::max_angle_deg == 1e6, "update the message");
    if (!(std::abs(v) <= tol::max_length_mm)) [[unlikely]] {
        fail_value(v);  // NaN fails the comparison too
    }
}

/// What the /POS text of a checked value is, as a number: 0 for the values written "0.000", else
/// ±round(|v| · 1000) (detail::scaled_magnitude, the digits to_chars_fixed prints). Two values
/// print the same exactly when their keys are equal: the text is "0.000", or the sign, the integer
/// part without a leading zero, the point and three decimals, all given by the key.
inline std::int64_t print_key(double v) noexcept {
    if (std::abs(v) < tol::print_zero) return 0;
    std::uint64_t n = 0;
    // |v| ≤ 1e6 (check_value), so |v| · 1000 < 2^63: the fast path always applies
    [[maybe_unused]] const bool fast = detail::scaled_magnitude(v, 3, n);
    const auto k = static_cast<std::int64_t>(n);
    return std::signbit(v) ? -k : k;
}

/// "00", "01", .. "99": two digits per step when a number is written.
constexpr std::array<char, 200> digit_pairs = [] {
    std::array<char, 200> a{};
    for (std::size_t i = 0; i < 100; ++i) {
        a[2 * i] = static_cast<char>('0' + i / 10);
        a[2 * i + 1] = static_cast<char>('0' + i % 10);
    }
    return a;
}();

/// Length of the /POS text of a value with this print_key: "0.000", or the sign, the digits of
/// the integer part (none when it is 0), the point and three decimals.
inline std::size_t number_length(std::int64_t key) noexcept {
    if (key == 0) return 5;
    const auto q = static_cast<std::uint64_t>(key < 0 ? -key : key) / 1000;  // ≤ 1e6
    const std::size_t digits = q == 0        ? 0
                               : q < 10      ? 1
                               : q < 100     ? 2
                               : q < 1000    ? 3
                               : q < 10000   ? 4
                               : q < 100000  ? 5
                               : q < 1000000 ? 6
                                             : 7;
    return (key < 0 ? 1 : 0) + digits + 4;
}

/// Writes the /POS text of a value with this print_key ending just before `end` (at most 12
/// characters, "-1000000.000"), backwards, and returns where it starts: three decimals, the
/// leading zero of |v| < 1 dropped (".215", "-.063"), "0.000" for key 0.
inline char* put_number_before(char* end, std::int64_t key) noexcept {
    char* s = end;
    if (key == 0) {
        s -= 5;
        std::memcpy(s, "0.000", 5);
        return s;
    }
    const auto n = static_cast<std::uint64_t>(key < 0 ? -key : key);
    auto q = static_cast<std::uint32_t>(n / 1000);  // ≤ 1e6
    const auto r = static_cast<std::uint32_t>(n % 1000);
    s -= 2;
    std::memcpy(s, &digit_pairs[(r % 100) * 2], 2);
    *--s = static_cast<char>('0' + r / 100);
    *--s = '.';
    while (q >= 100) {
        s -= 2;
        std::memcpy(s, &digit_pairs[(q % 100) * 2], 2);
        q /= 100;
    }
    if (q >= 10) {
        s -= 2;
        std::memcpy(s, &digit_pairs[q * 2], 2);
    } else if (q != 0) {
        *--s = static_cast<char>('0' + q);
    }
    if (key < 0) *--s = '-';
    return s;
}

/// The room put_field may write: a field of up to 16 characters is padded by one store of 16 blanks.
constexpr std::size_t field_room = 16;

/// Writes the /POS text of `v` right-aligned in a field of `width` (≤ 16) characters, widening
/// when the number is longer, at `p`, which must have field_room bytes of room; returns the end.
/// Throws as check_value.
inline char* put_field(char* p, double v, std::size_t width) {
    check_value(v);
    const std::int64_t key = print_key(v);
    const std::size_t len = number_length(key);
    std::memcpy(p, "                ", field_room);  // the padding, and blanks the number overwrites
    char* const end = p + (len < width ? width : len);
    put_number_before(end, key);
    return end;
}

void append_number(std::string& out, double v) {
    check_value(v);
    char buf[16];
    char* const end = buf + sizeof buf;
    const char* s = put_number_before(end, print_key(v));
    out.append(s, static_cast<std::size_t>(end - s));
}

void append_field(std::string& out, double v, std::size_t width = 10) {
    check_value(v);
    char buf[16];
    char* const end = buf + sizeof buf;
    const char* s = put_number_before(end, print_key(v));
    const auto len = static_cast<std::size_t>(end - s);
    if (len < width) out.append(width - len, ' ');
    out.append(s, static_cast<std::size_t>(end - s));
}

/// Values more than this apart never print the same: the text is sign · round(|v| · 1000)
/// (0 for the values that print as zero, where the rounding gives 0 too), which is monotone in v
/// and steps by at least one for every 0.001 (the margin covers the rounding of a − b).
constexpr double never_same_gap = 1.1e-3;

inline bool prints_same_value(double a, double b) {
    if (a == b) return true;
    check_value(a);
    check_value(b);
    if (std::abs(a - b) > never_same_gap) return false;  // most edited values: no rounding needed
    return print_key(a) == print_key(b);
}

bool prints_same_axes(const std::vector<AxisValue>& a, const std::vector<AxisValue>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].unit != b[i].unit || a[i].untaught != b[i].untaught) return false;
        if (!a[i].untaught && !prints_same_value(a[i].value, b[i].value)) return false;
    }
    return true;
}

// ---- numbers in the format of their token (groups read from a file) ----------------------------

using ls_internal::NumberFormat;

/// The text of a value in the format of its token: plain with the token's decimals, the leading
/// zero of |v| < 1 dropped (".215", "-.063") as controllers write it, and every value that rounds
/// to zero written as zero ("0.000", "0.000000", "0.00"); or in exponent notation with the
/// token's mantissa digits, exponent letter, '+' and exponent digits. (Controllers write a tiny
/// non-zero value ".000" or "-.000"; a computed value that rounds to zero is rounding noise whose
/// sign means nothing — a joint at 0.000 shifted and shifted back is 1e-14 — so it is written as
/// the zero it stands for, as the regenerating writer does: docs/fanuc-ls.md, section 3.)
/// `buf` has 64 bytes; returns the text in it. Throws as check_value.
std::string_view format_in(double v, const NumberFormat& f, char* buf) {
    check_value(v);
    char* const end = buf + 64;
    if (!f.exponent && f.decimals == 3 && f.point) {
        const char* s = put_number_before(end, print_key(v));
        return {s, static_cast<std::size_t>(end - s)};
    }
    if (!f.exponent) {
        const auto r = std::to_chars(buf + 1, end, v == 0.0 ? 0.0 : v, std::chars_format::fixed, f.decimals);
        char* s = buf + 1;
        char* e = r.ptr;
        const bool zero =
            std::string_view(s, static_cast<std::size_t>(e - s)).find_first_of("123456789") == std::string_view::npos;
        if (zero) {
            if (*s == '-') ++s;  // "0.000000": every value that rounds to zero
        } else {
            // drop the leading zero before the point (".5", "-.063"), as controllers write it
            const bool neg = *s == '-';
            char* digit = neg ? s + 1 : s;
            if (digit[0] == '0' && digit + 1 < e && digit[1] == '.') {
                if (neg) {
                    digit[0] = '-';
                    s = digit;
                } else {
                    s = digit + 1;
                }
            }
        }
        if (f.point && f.decimals == 0) *e++ = '.';
        return {s, static_cast<std::size_t>(e - s)};
    }
    // exponent notation: the mantissa as printf's %.*e writes it, then the exponent as the token's
    char tmp[64];
    const int n = std::snprintf(tmp, sizeof tmp, "%.*e", static_cast<int>(f.decimals), v == 0.0 ? 0.0 : v);
    const std::string_view t(tmp, static_cast<std::size_t>(n));
    const std::size_t epos = t.find('e');
    const std::string_view mantissa = t.substr(0, epos);
    const int exp10 = std::atoi(tmp + epos + 1);
    char* p = buf;
    std::memcpy(p, mantissa.data(), mantissa.size());
    p += mantissa.size();
    if (f.point && f.decimals == 0) *p++ = '.';
    *p++ = f.exp_letter;
    if (exp10 < 0) {
        *p++ = '-';
    } else if (f.exp_plus) {
        *p++ = '+';
    }
    char digits[8];
    const auto dr = std::to_chars(digits, digits + sizeof digits, exp10 < 0 ? -exp10 : exp10);
    const auto nd = static_cast<std::size_t>(dr.ptr - digits);
    for (std::size_t k = nd; k < f.exp_digits; ++k) *p++ = '0';
    std::memcpy(p, digits, nd);
    p += nd;
    return {buf, static_cast<std::size_t>(p - buf)};
}

/// What a plain value prints as with `decimals` (≠ 3) digits, as a comparable text: the text of
/// to_chars, without the sign when every digit is zero (all values that round to zero are zero).
std::string_view plain_key(double v, int decimals, char* buf) {
    const auto r = std::to_chars(buf, buf + 64, v, std::chars_format::fixed, decimals);
    std::string_view s(buf, static_cast<std::size_t>(r.ptr - buf));
    if (!s.empty() && s.front() == '-' && s.find_first_of("123456789") == std::string_view::npos) s.remove_prefix(1);
    return s;
}

// ---- the tokens of a group's raw text ----------------------------------------------------------

/// Slots of the tokens of a group: X..R (0..5) or J1..J9 (0..8), E1..E3 (9..11), UF, UT, CONFIG.
constexpr int slot_extended = 9;
constexpr int slot_uf = 12;
constexpr int slot_ut = 13;
constexpr int slot_config = 14;
constexpr int slot_count = 15;

/// One token of a group's raw: its field (from just after '=' or ':', blanks included, or the
/// CONFIG text between the quotes), where the number starts and where it ends.
struct RawToken {
    std::uint32_t field = 0;
    std::uint32_t begin = 0;
    std::uint32_t end = 0;
    std::int8_t slot = -1;
    bool stars = false;
    bool exponent = false;  ///< the number has an exponent
};

/// The characters of a number before an exponent: digits, '.', '-', '+' (a table: one load a byte).
constexpr std::array<bool, 256> number_chars = [] {
    std::array<bool, 256> t{};
    for (char c : std::string_view("0123456789.-+")) t[static_cast<unsigned char>(c)] = true;
    return t;
}();

/// True when scan_raw may start at the first '=' of g's raw text: nothing before the values holds
/// one (a CONFIG text kept as found might).
inline bool values_from_first_equals(const PositionGroup& g) noexcept {
    return !g.has_config || g.config_text.find('=') == std::string::npos;
}

/// Offset of the first '=' in d[from, n), or n: eight bytes per step (the values of a group are
/// ~25 bytes apart), then byte by byte.
inline std::size_t find_equals(const char* d, std::size_t from, std::size_t n) noexcept {
    std::size_t k = from;
    if constexpr (std::endian::native == std::endian::little) {
        constexpr std::uint64_t ones = 0x0101010101010101ULL;
        constexpr std::uint64_t highs = 0x8080808080808080ULL;
        while (k + 8 <= n) {
            std::uint64_t w = 0;
            std::memcpy(&w, d + k, 8);
            const std::uint64_t x = w ^ (ones * static_cast<std::uint8_t>('='));
            // the lowest flagged byte is the first '=' (a borrow only flags bytes above a zero)
            const std::uint64_t t = (x - ones) & ~x & highs;
            if (t != 0) return k + static_cast<std::size_t>(std::countr_zero(t)) / 8;
            k += 8;
        }
    }
    while (k < n && d[k] != '=') ++k;
    return k;
}

/// The end of the value token at d[j..n): "********" (stars), or a number with an optional
/// exponent (e, E, a sign, digits; `exponent` set). j itself when there is none.
std::size_t value_token_end(const char* d, std::size_t j, std::size_t n, bool& stars, bool& exponent) noexcept {
    if (j < n && d[j] == '*') {
        while (j < n && d[j] == '*') ++j;
        stars = true;
        return j;
    }
    while (j < n && number_chars[static_cast<unsigned char>(d[j])]) ++j;
    if (j < n && (d[j] == 'e' || d[j] == 'E')) {
        exponent = true;
        ++j;
        if (j < n && (d[j] == '+' || d[j] == '-')) ++j;
        while (j < n && ls_internal::is_digit(d[j])) ++j;
    }
    return j;
}

/// Scans a group's raw text as the reader accepted it, calling visit(token) for each token in file
/// order (UF, UT, CONFIG, then the values); visit returns false to stop (the scan then returns
/// true). False when the text is not as expected (the caller then writes the group regenerated).
/// The values are found by their '=' (the text between is names, units and separators):
/// this runs for every changed group.
/// `frames`: visit UF, UT and the CONFIG text too; else the scan starts at the first '=' (the
/// caller checks that the CONFIG text holds none, see values_from).
template <class Visit>
bool scan_raw(std::string_view raw, Visit visit, bool frames) {
    using ls_internal::is_blank;
    using ls_internal::is_digit;
    using ls_internal::is_word;
    using ls_internal::is_ws;
    using ls_internal::upper;
    const std::size_t n = raw.size();
    const char* d = raw.data();
    std::size_t i = 0;
    if (frames) {
        while (i < n && d[i] != ':') ++i;  // "   GPk:"
        if (i == n) return false;
        ++i;
        for (int slot : {slot_uf, slot_ut}) {
            while (i < n && is_ws(d[i])) ++i;
            if (i + 2 > n || upper(d[i]) != 'U' || upper(d[i + 1]) != (slot == slot_uf ? 'F' : 'T')) return false;
            i += 2;
            while (i < n && is_blank(d[i])) ++i;
            if (i == n || d[i] != ':') return false;
            ++i;
            while (i < n && is_blank(d[i])) ++i;
            const std::size_t b = i;
            if (i < n && upper(d[i]) == 'F') {
                ++i;
            } else {
                while (i < n && is_digit(d[i])) ++i;
            }
            if (i == b) return false;
            if (!visit(RawToken{static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(b),
                                static_cast<std::uint32_t>(i), static_cast<std::int8_t>(slot), false})) {
                return true;
            }
            while (i < n && is_blank(d[i])) ++i;
            if (i < n && d[i] == ',') ++i;
        }
        // the CONFIG text: between quotes before the first '=' (a group has no other quotes); loops,
        // not memchr: the distances are a few bytes
        std::size_t q = i;
        while (q < n && d[q] != '\'' && d[q] != '=') ++q;
        if (q < n && d[q] == '\'') {
            const std::size_t b = q + 1;
            i = b;
            while (i < n && d[i] != '\'') ++i;
            if (i == n) return false;
            if (!visit(RawToken{static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(b),
                                static_cast<std::uint32_t>(i), static_cast<std::int8_t>(slot_config), false})) {
                return true;
            }
            ++i;
        }
    }
    while (i < n) {
        const std::size_t at = find_equals(d, i, n);
        if (at == n) break;
        std::size_t e = at;
        while (e > i && is_blank(d[e - 1])) --e;
        std::size_t w = e;
        while (w > i && is_word(d[w - 1])) --w;
        const auto ax = ls_internal::axis_name({d + w, e - w});
        if (!ax) return false;
        std::size_t j = at + 1;
        while (j < n && is_blank(d[j])) ++j;
        const std::size_t b = j;
        bool stars = false;
        bool exponent = false;
        j = value_token_end(d, j, n, stars, exponent);
        if (j == b) return false;
        const int slot = ax->kind == ls_internal::AxisKind::Extended ? slot_extended + ax->index - 1
                         : ax->kind == ls_internal::AxisKind::Joint  ? ax->index - 1
                                                                     : ax->index;
        if (!visit(RawToken{static_cast<std::uint32_t>(at + 1), static_cast<std::uint32_t>(b),
                            static_cast<std::uint32_t>(j), static_cast<std::int8_t>(slot), stars, exponent})) {
            return true;
        }
        i = j;
    }
    return true;
}

/// Visits the value tokens of g from the fields the reader recorded (PositionGroup::value_fields),
/// in file order, without scanning the rest of `raw`; false (nothing visited) when they are not
/// all known and in slot order, for the caller to scan_raw instead.
template <class Visit>
bool visit_recorded_values(const PositionGroup& g, Visit& visit) {
    const std::size_t values = g.representation == Representation::Cartesian ? 6 : g.joints.size();
    const std::size_t ext = g.extended_axes.size();
    if (values > 9 || ext > 3) return false;
    const auto& at = g.value_fields;
    const std::size_t n = g.raw.size();
    std::size_t last = 0;
    for (std::size_t k = 0; k < values + ext; ++k) {
        const std::size_t slot = k < values ? k : slot_extended + (k - values);
        if (at[slot] <= last || at[slot] >= n) return false;
        last = at[slot];
    }
    const char* d = g.raw.data();
    for (std::size_t k = 0; k < values + ext; ++k) {
        const std::size_t slot = k < values ? k : slot_extended + (k - values);
        std::size_t j = at[slot];
        const std::size_t field = j;
        while (j < n && ls_internal::is_blank(d[j])) ++j;
        const std::size_t b = j;
        bool stars = false;
        bool exponent = false;
        j = value_token_end(d, j, n, stars, exponent);
        if (!visit(RawToken{static_cast<std::uint32_t>(field), static_cast<std::uint32_t>(b),
                            static_cast<std::uint32_t>(j), static_cast<std::int8_t>(slot), stars, exponent})) {
            return true;
        }
    }
    return true;
}

/// visit(token) for the tokens of g: the values from the recorded fields when `frames` is false
/// and they are known, else every token by scan_raw (UF, UT and CONFIG too when `frames`).
template <class Visit>
bool visit_tokens(const PositionGroup& g, Visit visit, bool frames) {
    if (!frames && visit_recorded_values(g, visit)) return true;
    return scan_raw(g.raw, visit, frames);
}

/// The format of a value token of `raw`: the usual 3 decimals without a call.
inline NumberFormat token_format(const char* raw, const RawToken& tok) noexcept {
    const std::size_t len = tok.end - tok.begin;
    // ".ddd" at the end: plain with 3 decimals (an exponent ends in its digits after e, E or a sign)
    const char* e = raw + tok.end;
    if (!tok.exponent && len >= 4 && e[-4] == '.' && ls_internal::is_digit(e[-3]) && ls_internal::is_digit(e[-2]) &&
        ls_internal::is_digit(e[-1])) {
        return NumberFormat{};
    }
    return ls_internal::number_format({raw + tok.begin, len});
}

/// The value of a slot (0..11) of a group.
double slot_value(const GroupValues& g, int slot) noexcept {
    if (slot >= slot_extended) return g.extended_axes[static_cast<std::size_t>(slot - slot_extended)].value;
    if (g.representation == Representation::Joint) return g.joints[static_cast<std::size_t>(slot)].value;
    switch (slot) {
        case 0: return g.xyzwpr.x;
        case 1: return g.xyzwpr.y;
        case 2: return g.xyzwpr.z;
        case 3: return g.xyzwpr.w;
        case 4: return g.xyzwpr.p;
        default: return g.xyzwpr.r;
    }
}

/// True when a and b have the same layout: group, representation, axes, their units and flags.
bool same_layout(const GroupValues& a, const GroupValues& b) noexcept {
    if (a.group != b.group || a.representation != b.representation || a.taught != b.taught ||
        a.has_config != b.has_config || a.untaught_xyzwpr != b.untaught_xyzwpr ||
        a.uframe.has_value() != b.uframe.has_value() || a.utool.has_value() != b.utool.has_value() ||
        a.joints.size() != b.joints.size() || a.extended_axes.size() != b.extended_axes.size()) {
        return false;
    }
    for (std::size_t k = 0; k < a.joints.size(); ++k) {
        if (a.joints[k].unit != b.joints[k].unit || a.joints[k].untaught != b.joints[k].untaught) return false;
    }
    for (std::size_t k = 0; k < a.extended_axes.size(); ++k) {
        if (a.extended_axes[k].unit != b.extended_axes[k].unit ||
            a.extended_axes[k].untaught != b.extended_axes[k].untaught) {
            return false;
        }
    }
    return true;
}

/// Writes a changed group read from a file by patching its raw text: every token whose value
/// prints as read in the token's own format is kept byte for byte, a changed value is written in
/// its token's format right-aligned in the token's field (the blanks after '=' belong to it; a
/// longer number widens the field, keeping one blank after '=' where there was one), UF, UT and
/// CONFIG only when they changed. False (nothing written) when the layout changed or the raw
/// text is not as expected: the caller regenerates the group.
bool patch_group(std::string& out, const PositionGroup& g) {
    const GroupValues& o = g.original;
    if (!same_layout(g, o) || !g.taught) return false;
    if ((g.uframe && *g.uframe < 0) || (g.utool && *g.utool < 0)) return false;  // write_group refuses
    std::string config;
    const bool config_changed = g.has_config && g.config_parsed && g.config != o.config;
    if (config_changed) config = g.config.to_string();
    // the patched text goes to a buffer on the stack (a resize of `out` would clear the room
    // first); a token grows by at most 32 bytes (a number is at most 26 characters, see format_in)
    const std::size_t most = g.raw.size() + slot_count * 32 + config.size();
    char local[1024];
    std::string heap;
    char* const start = most <= sizeof local ? local : (heap.resize(most), heap.data());
    char* p = start;
    const char* raw = g.raw.data();
    const std::size_t values = g.representation == Representation::Cartesian ? 6 : g.joints.size();
    const std::size_t ext = g.extended_axes.size();
    std::size_t prev = 0;
    std::size_t seen = 0;
    bool bad = false;
    char buf[64];
    // (scan_raw visits UF, UT and CONFIG too when they changed, or when a CONFIG text holds '=')
    const bool frames = g.uframe != o.uframe || g.utool != o.utool || config_changed || !values_from_first_equals(g);
    const bool scanned = visit_tokens(
        g,
        [&](const RawToken& tok) {
            std::string_view text;
            const int s = tok.slot;
            ++seen;
            if (s == slot_uf || s == slot_ut) {
                const std::optional<int>& now = s == slot_uf ? g.uframe : g.utool;
                const std::optional<int>& was = s == slot_uf ? o.uframe : o.utool;
                if (now == was) return true;
                text = {buf, static_cast<std::size_t>(std::to_chars(buf, buf + 16, *now).ptr - buf)};
            } else if (s == slot_config) {
                if (!g.has_config) return !(bad = true);
                if (!config_changed) return true;
                text = config;
            } else {
                if (tok.stars || (s < slot_extended ? static_cast<std::size_t>(s) >= values
                                                    : static_cast<std::size_t>(s - slot_extended) >= ext)) {
                    return !(bad = true);
                }
                const double now = slot_value(g, s);
                const double was = slot_value(o, s);
                if (now == was) return true;
                const NumberFormat f = token_format(raw, tok);
                if (ls_internal::prints_same_in(now, was, f)) return true;
                text = format_in(now, f, buf);
            }
            std::memcpy(p, raw + prev, tok.field - prev);
            p += tok.field - prev;
            const std::size_t width = tok.end - tok.field;
            const std::size_t least = text.size() + (tok.begin > tok.field ? 1 : 0);
            const std::size_t pad = (width > least ? width : least) - text.size();
            std::memset(p, ' ', pad);
            p += pad;
            if (!text.empty()) std::memcpy(p, text.data(), text.size());
            p += text.size();
            prev = tok.end;
            return true;
        },
        frames);
    // every token seen once: UF, UT, the CONFIG text when the group has one (when scanned), every value
    if (!scanned || bad || seen != (frames ? 2 + (g.has_config ? 1 : 0) : 0) + values + ext) return false;
    std::memcpy(p, raw + prev, g.raw.size() - prev);
    p += g.raw.size() - prev;
    out.append(start, static_cast<std::size_t>(p - start));
    return true;
}

/// True when some value of the group is flagged "********".
bool any_value_flagged(const GroupValues& g) noexcept {
    for (bool u : g.untaught_xyzwpr) {
        if (u) return true;
    }
    for (const auto& j : g.joints) {
        if (j.untaught) return true;
    }
    for (const auto& e : g.extended_axes) {
        if (e.untaught) return true;
    }
    return false;
}

/// An untaught group without any value flagged: every value is written "********".
bool all_values_untaught(const GroupValues& g) noexcept { return !g.taught && !any_value_flagged(g); }

std::string_view first_eol(std::string_view raw) noexcept {
    // a loop, not find_first_of("\r\n"), which calls memchr over the set for every byte
    std::size_t k = 0;
    while (k < raw.size() && raw[k] != '\r' && raw[k] != '\n') ++k;
    if (k == raw.size()) return {};
    if (raw[k] == '\r' && k + 1 < raw.size() && raw[k + 1] == '\n') return raw.substr(k, 2);
    return raw.substr(k, 1);
}

void ensure_line_start(std::string& out, std::string_view eol) {
    if (!out.empty() && out.back() != '\n' && out.back() != '\r') out += eol;
}

/// Writes a group's text straight into the output: write_group makes room for the most the group
/// can take (the constructor), writes through a pointer and gives back what it did not use
/// (finish). No temporaries and no capacity check per piece: this runs for every regenerated group.
class GroupText {
public:
    GroupText(std::string& out, std::size_t most) : out_(out), start_(out.size()) {
        out_.resize(start_ + most);
        p_ = out_.data() + start_;
    }
    GroupText(const GroupText&) = delete;
    GroupText& operator=(const GroupText&) = delete;
    /// Gives back the room not used.
    void finish() { out_.resize(static_cast<std::size_t>(p_ - out_.data())); }

    void put(char c) noexcept { *p_++ = c; }
    /// A unit, "  mm" or " deg" (four characters: one store).
    void unit(bool mm) noexcept {
        std::memcpy(p_, mm ? "  mm" : " deg", 4);
        p_ += 4;
    }
    /// A line end: "\r\n" and "\n" without a call to memcpy.
    void line_end(std::string_view eol) noexcept {
        if (eol.size() <= 2) {
            for (char c : eol) *p_++ = c;
        } else {
            put(eol);
        }
    }
    void put(std::string_view s) noexcept {
        if (s.empty()) return;  // (a default string_view's data() is null, which memcpy must not get)
        std::memcpy(p_, s.data(), s.size());
        p_ += s.size();
    }
    /// A small non-negative number (1..9, a group or axis number) as one digit.
    void digit(std::size_t d) noexcept { *p_++ = static_cast<char>('0' + d); }
    /// An UF / UT number, or 'F' when untaught (nullopt); the number is ≥ 0 (write_group checks).
    void frame_number(const std::optional<int>& n) noexcept {
        if (!n) {
            *p_++ = 'F';
            return;
        }
        p_ = std::to_chars(p_, p_ + 10, *n).ptr;  // ≤ 10 digits
    }
    /// A value right-aligned in a field of `width` (≤ 16) characters, widening when longer (the
    /// room of the group includes field_room after its last item, see write_group).
    void field(double v, std::size_t width) { p_ = put_field(p_, v, width); }

    /// "\tJ1=    25.000 deg": an axis written by name, its value (or " ********") and unit.
    void axis(char letter, std::size_t index, const AxisValue& v, bool untaught) {
        put('\t');
        put(letter);
        digit(index);
        put('=');
        if (untaught) {
            put(" ********");
        } else {
            field(v.value, 10);
        }
        unit(v.unit == AxisUnit::Mm);
    }

private:
    std::string& out_;
    std::size_t start_;
    char* p_ = nullptr;
};

/// The most one value item of a group takes without the name prefix: "\tE1=-1000000.000  mm,"
/// and a line end of `eol_size` bytes (a field widens to at most 12 characters).
constexpr std::size_t max_item_bytes = 1 + 2 + 3 + 12 + 4 + 1;

/// A CONFIG the writer is to write (a changed or new group) must be one the reader takes back:
/// the letters N/F, U/D, T/B and turn numbers within ±max_turn_number (one digit, as
/// controllers print them). Throws Error(InvalidArgument) / Error(OutOfRange).
void check_writable_config(const Position& p, const PositionGroup& g) {
    if (!g.has_config || !g.config_parsed || g.representation != Representation::Cartesian) return;
    const Config& c = g.config;
    const bool letters = (c.wrist == Wrist::NoFlip || c.wrist == Wrist::Flip) &&
                         (c.elbow == Elbow::Up || c.elbow == Elbow::Down) &&
                         (c.arm == Arm::Front || c.arm == Arm::Back);
    if (!letters) {
        detail::fail(ErrorCode::InvalidArgument, "GP", g.group, " of P[", p.number,
                     "] has a CONFIG whose letters are not N/F, U/D, T/B: set Config::wrist, elbow and arm from "
                     "their enumerations");
    }
    for (std::size_t k = 0; k < c.turns.size(); ++k) {
        if (c.turns[k] < -max_turn_number || c.turns[k] > max_turn_number) {
            detail::fail(ErrorCode::OutOfRange, "GP", g.group, " of P[", p.number, "] has CONFIG turn number ",
                         c.turns[k], " (the ", k + 1,
                         k == 0   ? "st"
                         : k == 1 ? "nd"
                                  : "rd",
                         "): controllers print one digit per turn number, so -", max_turn_number, "..", max_turn_number,
                         " can be written; check the edit that set it");
        }
    }
}

void write_group(std::string& out, const PositionGroup& g, std::string_view eol) {
    if (g.group < 1 || g.group > max_motion_groups) {
        detail::fail(ErrorCode::InvalidArgument, "a position group is GP", g.group, ": groups are GP1 to GP",
                     max_motion_groups);
    }
    if (g.extended_axes.size() > 3) {
        detail::fail(ErrorCode::InvalidArgument, "GP", g.group, " has ", g.extended_axes.size(),
                     " extended axes: at most 3 (E1..E3) can be written");
    }
    if (g.uframe && *g.uframe < 0) {
        detail::fail(ErrorCode::OutOfRange, "GP", g.group, " has UF ", *g.uframe, ": frame numbers are 0 or more");
    }
    if (g.utool && *g.utool < 0) {
        detail::fail(ErrorCode::OutOfRange, "GP", g.group, " has UT ", *g.utool, ": tool numbers are 0 or more");
    }
    const bool cartesian = g.representation == Representation::Cartesian;
    if (!cartesian && (g.joints.empty() || g.joints.size() > max_joints)) {
        // (checked before anything is written; nothing above throws, so the error is the same)
        detail::fail(ErrorCode::InvalidArgument, "the joint group GP", g.group, " has ", g.joints.size(),
                     " joints: 1 to ", max_joints, " (J1..J9) can be written");
    }
    const bool all_stars = all_values_untaught(g);
    // the CONFIG text: as found while the CONFIG is as read (or not readable), else regenerated
    std::string regenerated_config;
    std::string_view config;
    std::string_view keyword;
    if (g.has_config) {
        const bool same_config = g.original.has_config && g.config == g.original.config && !g.config_text.empty();
        if (same_config || !g.config_parsed) {
            config = g.config_text;
        } else {
            regenerated_config = g.config.to_string();
            config = regenerated_config;
        }
        keyword = g.config_keyword.empty() ? std::string_view("CONFIG") : std::string_view(g.config_keyword);
    }
    const std::size_t items = cartesian ? 6 + g.extended_axes.size() : g.joints.size() + g.extended_axes.size();
    // "   GPk:" eol "\tUF : n, UT : n,\t" "\tKEYWORD : '...'," eol, then the items and their lines
    const std::size_t most = 7 + 6 + 10 + 7 + 10 + 2 + 2 + keyword.size() + 4 + config.size() + 2 +
                             items * (max_item_bytes + g.name_prefix.size()) + (items + 3) * eol.size() + field_room;
    GroupText t(out, most);
    t.put("   GP");
    t.digit(static_cast<std::size_t>(g.group));
    t.put(':');
    t.line_end(eol);
    t.put("\tUF : ");
    t.frame_number(g.uframe);
    t.put(", UT : ");
    t.frame_number(g.utool);
    t.put(",\t");
    if (g.has_config) {
        t.put('\t');
        t.put(keyword);
        t.put(" : '");
        t.put(config);
        t.put("',");
    }
    t.line_end(eol);
    // a group whose every value is "********" is written as controllers write it: no ',' after
    // "R = ******** deg" and "E1 = ********  mm" on the next line
    bool every_value_starred = all_stars;
    if (!all_stars && cartesian) {
        every_value_starred = !g.taught;
        for (bool u : g.untaught_xyzwpr) every_value_starred = every_value_starred && u;
        for (const auto& e : g.extended_axes) every_value_starred = every_value_starred && e.untaught;
    }
    if (cartesian) {
        static constexpr char names[6] = {'X', 'Y', 'Z', 'W', 'P', 'R'};
        const double v[6] = {g.xyzwpr.x, g.xyzwpr.y, g.xyzwpr.z, g.xyzwpr.w, g.xyzwpr.p, g.xyzwpr.r};
        for (std::size_t k = 0; k < 6; ++k) {
            t.put('\t');
            t.put(g.name_prefix);
            t.put(names[k]);
            t.put(" = ");
            if (all_stars || g.untaught_xyzwpr[k]) {
                t.put("********");  // "X = ********  mm"
            } else {
                t.field(v[k], 9);  // "X =   550.000": a blank, then 9 wide (widening beyond)
            }
            t.unit(k < 3);
            if (k == 2) {
                t.put(',');
                t.line_end(eol);
            } else if (k < 5) {
                t.put(',');
            }
        }
        if (!g.extended_axes.empty() && !every_value_starred) t.put(',');
        t.line_end(eol);
    } else {
        for (std::size_t k = 0; k < g.joints.size(); ++k) {
            t.axis('J', k + 1, g.joints[k], all_stars || g.joints[k].untaught);
            const bool last = k + 1 == g.joints.size();
            if (!last || !g.extended_axes.empty()) t.put(',');
            if (last || k % 3 == 2) t.line_end(eol);
        }
    }
    for (std::size_t k = 0; k < g.extended_axes.size(); ++k) {
        if (cartesian && every_value_starred) {
            t.put("\tE");  // "E1 = ********  mm"
            t.digit(k + 1);
            t.put(" = ********");
            t.unit(g.extended_axes[k].unit == AxisUnit::Mm);
        } else {
            t.axis('E', k + 1, g.extended_axes[k], all_stars || g.extended_axes[k].untaught);
        }
        if (k + 1 < g.extended_axes.size()) {
            t.put(',');
        } else {
            t.line_end(eol);
        }
    }
    t.finish();
}

void write_position(std::string& out, const Position& p, std::string_view default_eol) {
    // the point's line end (of its header line, else the program's), looked up only when needed:
    // a point whose header and footer are kept and whose groups have their own needs none
    std::optional<std::string_view> point_eol;
    auto eol = [&]() -> std::string_view {
        if (!point_eol) {
            point_eol = first_eol(p.header_raw);
            if (point_eol->empty()) point_eol = default_eol;
        }
        return *point_eol;
    };
    out += p.leading_raw;
    const bool header_same = !p.header_raw.empty() && p.number == p.original_number && p.comment == p.original_comment;
    if (header_same) {
        out += p.header_raw;
    } else {
        if (p.number < 1) {
            detail::fail(ErrorCode::InvalidArgument, "a position has number ", p.number, ": P[] numbers start at 1");
        }
        if (p.comment && p.comment->find_first_of("\"\r\n") != std::string::npos) {
            detail::fail(ErrorCode::InvalidArgument, "the comment of P[", p.number,
                         "] contains a quote or a line break: /POS comments cannot hold them");
        }
        ensure_line_start(out, eol());
        out += "P[";
        out += std::to_string(p.number);
        if (p.comment) {
            out += ":\"";
            out += *p.comment;
            out += '"';
        }
        out += "]{";
        out += eol();
    }
    for (const auto& g : p.groups) {
        // (prints_same is true for values equal to those read, so no `g == g.original` first)
        // a group read from a file: its raw text while the values are those read, else patched
        // (patch_group); a group not read from a file, or whose layout changed, is regenerated
        if (!g.raw.empty() && static_cast<const GroupValues&>(g) == g.original) {
            out += g.raw;
            continue;
        }
        check_writable_config(p, g);
        if (!g.raw.empty() && patch_group(out, g)) {
            // patched
        } else {
            std::string_view geol = first_eol(g.raw);
            if (geol.empty()) geol = eol();
            ensure_line_start(out, geol);
            write_group(out, g, geol);
        }
    }
    if (p.footer_raw.empty()) {
        ensure_line_start(out, eol());
        out += "};";
        out += eol();
    } else {
        out += p.footer_raw;
    }
}

template <typename Lines>
void append_lines(std::string& out, const Lines& lines) {
    // one resize for all the lines, then copies through a pointer (an append per piece costs more
    // than the copy of a 30-byte /MN line)
    std::size_t n = 0;
    for (const auto& l : lines) n += l.text.size() + l.eol.size();
    const std::size_t start = out.size();
    out.resize(start + n);
    char* p = out.data() + start;
    for (const auto& l : lines) {
        if (!l.text.empty()) std::memcpy(p, l.text.data(), l.text.size());
        p += l.text.size();
        for (char c : l.eol) *p++ = c;
    }
}

template <typename Lines>
std::string_view find_eol(const Lines& lines) {
    for (const auto& l : lines) {
        if (!l.eol.empty()) return l.eol;
    }
    return {};
}

std::string_view default_eol(const Program& p) {
    for (auto e : {find_eol(p.prog_lines), find_eol(p.attr_lines), find_eol(p.mn_lines), find_eol(p.pos_lines)}) {
        if (!e.empty()) return e;
    }
    return "\r\n";
}

}  // namespace

// ---- shared with the edits ------------------------------------------------------------------

bool ls_internal::prints_same(const GroupValues& a, const GroupValues& b) {
    if (a.group != b.group || a.uframe != b.uframe || a.utool != b.utool || a.representation != b.representation ||
        a.taught != b.taught || a.has_config != b.has_config || (a.has_config && a.config != b.config)) {
        return false;
    }
    if (all_values_untaught(a) || all_values_untaught(b)) {
        // every value "********": only the layout counts
        return all_values_untaught(a) == all_values_untaught(b) && a.joints.size() == b.joints.size() &&
               a.extended_axes.size() == b.extended_axes.size();
    }
    if (a.representation == Representation::Cartesian) {
        if (a.untaught_xyzwpr != b.untaught_xyzwpr) return false;
        if (!prints_same_xyzwpr(a.xyzwpr, b.xyzwpr, a.untaught_xyzwpr)) return false;
    } else if (!prints_same_axes(a.joints, b.joints)) {
        return false;
    }
    return prints_same_axes(a.extended_axes, b.extended_axes);
}

bool ls_internal::prints_same_xyzwpr(const Xyzwpr& a, const Xyzwpr& b, const std::array<bool, 6>& untaught) {
    return (untaught[0] || prints_same_value(a.x, b.x)) && (untaught[1] || prints_same_value(a.y, b.y)) &&
           (untaught[2] || prints_same_value(a.z, b.z)) && (untaught[3] || prints_same_value(a.w, b.w)) &&
           (untaught[4] || prints_same_value(a.p, b.p)) && (untaught[5] || prints_same_value(a.r, b.r));
}

ls_internal::NumberFormat ls_internal::number_format(std::string_view token) noexcept {
    NumberFormat f;
    std::size_t k = 0;
    const std::size_t n = token.size();
    while (k < n && token[k] != '.' && token[k] != 'e' && token[k] != 'E') ++k;
    std::size_t decimals = 0;
    f.point = k < n && token[k] == '.';
    if (f.point) {
        ++k;
        while (k < n && token[k] != 'e' && token[k] != 'E') ++k, ++decimals;
    }
    f.decimals = static_cast<std::uint8_t>(decimals < 17 ? decimals : 17);  // a double holds 17 digits
    if (k < n) {
        f.exponent = true;
        f.exp_letter = token[k++];
        f.exp_plus = k < n && (token[k] == '+' || token[k] == '-');  // "e-01": signed exponents
        if (f.exp_plus) ++k;
        f.exp_digits = static_cast<std::uint8_t>(n - k < 4 ? n - k : 4);
    }
    return f;
}

bool ls_internal::prints_same_in(double a, double b, const NumberFormat& f) {
    if (a == b) return true;
    if (!f.exponent && f.decimals == 3) return prints_same_value(a, b);
    check_value(a);
    check_value(b);
    char ba[64];
    char bb[64];
    if (!f.exponent) {
        static constexpr double unit[] = {1e0,  1e-1,  1e-2,  1e-3,  1e-4,  1e-5,  1e-6,  1e-7,  1e-8,
                                          1e-9, 1e-10, 1e-11, 1e-12, 1e-13, 1e-14, 1e-15, 1e-16, 1e-17};
        if (std::abs(a - b) > 1.1 * unit[f.decimals]) return false;  // most edited values
        return plain_key(a, f.decimals, ba) == plain_key(b, f.decimals, bb);
    }
    return format_in(a, f, ba) == format_in(b, f, bb);
}

namespace {

/// prints_same_in for the values new_value(slot) and those of the taught group g read from a
/// file, each in the format of its token in g.raw; the scan stops at the first value that changed
/// (a shift: at X). nullopt when g.raw does not hold g's values as expected.
template <class NewValue>
std::optional<bool> values_print_same(NewValue new_value, const PositionGroup& g) {
    const std::size_t values = g.representation == Representation::Cartesian ? 6 : g.joints.size();
    const std::size_t ext = g.extended_axes.size();
    std::size_t seen = 0;
    bool same = true;
    bool bad = false;
    const bool scanned = visit_tokens(
        g,
        [&](const RawToken& tok) {
            if (tok.slot >= slot_uf) return true;
            const int s = tok.slot;
            if (tok.stars || (s < slot_extended ? static_cast<std::size_t>(s) >= values
                                                : static_cast<std::size_t>(s - slot_extended) >= ext)) {
                bad = true;
                return false;
            }
            ++seen;
            const double a = new_value(s);
            const double b = slot_value(g, s);
            if (a == b) return true;
            const NumberFormat f = token_format(g.raw.data(), tok);
            if (!ls_internal::prints_same_in(a, b, f)) {
                same = false;
                return false;
            }
            return true;
        },
        !values_from_first_equals(g));
    if (!scanned || bad) return std::nullopt;
    if (!same) return false;
    if (seen != values + ext) return std::nullopt;
    return true;
}

}  // namespace

bool ls_internal::prints_same_as_written(const GroupValues& nv, const PositionGroup& g) {
    if (g.raw.empty() || !same_layout(nv, g) || !g.taught) return prints_same(nv, g);
    if (nv.uframe != g.uframe || nv.utool != g.utool || (nv.has_config && nv.config != g.config)) return false;
    const auto same = values_print_same([&](int slot) { return slot_value(nv, slot); }, g);
    return same ? *same : prints_same(nv, g);
}

bool ls_internal::prints_same_xyzwpr_as_written(const Xyzwpr& v, const PositionGroup& g) {
    if (g.raw.empty() || !g.taught || g.representation != Representation::Cartesian) {
        return prints_same_xyzwpr(v, g.xyzwpr, g.untaught_xyzwpr);
    }
    const double w[6] = {v.x, v.y, v.z, v.w, v.p, v.r};
    const auto same = values_print_same(
        [&](int slot) { return slot < 6 ? w[static_cast<std::size_t>(slot) % 6] : slot_value(g, slot); }, g);
    return same ? *same : prints_same_xyzwpr(v, g.xyzwpr, g.untaught_xyzwpr);
}

// ---- public ----------------------------------------------------------------------------------

std::string to_ls_text(const Program& program) {
    std::string out;
    std::size_t size = 0;
    for (const auto& p : program.positions) {
        size += p.leading_raw.size() + p.header_raw.size() + p.footer_raw.size();
        for (const auto& g : p.groups) size += g.raw.empty() ? 256 : g.raw.size();
    }
    out.reserve(size + 64 * (program.mn_lines.size() + program.attr_lines.size() + 8));
    const std::string_view eol = default_eol(program);
    append_lines(out, program.prog_lines);
    append_lines(out, program.attr_lines);
    append_lines(out, program.appl_lines);
    append_lines(out, program.mn_lines);
    if (program.pos_lines.empty() && !program.positions.empty()) {
        ensure_line_start(out, eol);
        out += "/POS";
        out += eol;
    }
    append_lines(out, program.pos_lines);
    for (const auto& p : program.positions) write_position(out, p, eol);
    out += program.pos_trailing_raw;
    if (!program.end_lines.empty()) ensure_line_start(out, eol);
    append_lines(out, program.end_lines);
    return out;
}

namespace {

// ---- temporary files of write_ls ---------------------------------------------------------------

/// A temporary file of write_ls whose writer may still be running is never removed by its age
/// unless it is older than this. A write creates its temporary, writes the whole text with one
/// fwrite, syncs and renames it within the one call: 100 MB at the library's ≥ 50 MB/s takes
/// seconds, so a temporary untouched for 10 minutes belongs to a write that was killed (or hangs
/// on a dead network disk, whose rename would fail anyway).
constexpr std::chrono::minutes stale_temporary_age{10};

/// The longest file name (bytes) of the file systems a program is written to: NAME_MAX of Linux
/// and macOS file systems, and NTFS's 255 characters. A fixed number, not pathconf(): the
/// temporary's name of one output must be the same on every machine sharing the directory, so
/// that each recognises the others' leftovers.
constexpr std::size_t max_file_name = 255;
/// What a temporary adds to the output's name at most: "." and ".tmp-", the host (≤ 32), '-', the
/// process number (≤ 10 digits), '-' and the random number (≤ 16 hex digits).
constexpr std::size_t temporary_extra = 1 + 5 + 32 + 1 + 10 + 1 + 16;
/// Output names up to this length appear whole in the temporary's name (189 bytes).
constexpr std::size_t max_name_in_temporary = max_file_name - temporary_extra;
/// A longer name is shortened to its first 172 bytes, '~' and 16 hex digits of its hash.
constexpr std::size_t shortened_name_keep = max_name_in_temporary - 17;
/// Symbolic links followed from the output name to the file (Linux's limit for a path is 40).
constexpr int max_link_hops = 40;

/// FNV-1a, 64 bits: a hash that is the same on every platform and version.
std::uint64_t fnv1a(std::string_view s) noexcept {
    std::uint64_t h = 14695981039346656037ULL;
    for (char c : s) {
        h ^= static_cast<unsigned char>(c);
        h *= 1099511628211ULL;
    }
    return h;
}

/// The output's name as its temporaries carry it: whole up to 189 bytes, else its first 172
/// bytes (not cutting a UTF-8 character), '~' and the hash of the whole name in 16 hex digits.
std::string temporary_name_part(const std::string& name) {
    if (name.size() <= max_name_in_temporary) return name;
    std::size_t keep = shortened_name_keep;
    while (keep > 0 && (static_cast<unsigned char>(name[keep]) & 0xC0U) == 0x80U) --keep;
    static constexpr char digits[] = "0123456789abcdef";
    std::string hash(16, '0');
    std::uint64_t h = fnv1a(name);
    for (std::size_t i = 16; i-- > 0; h >>= 4) hash[i] = digits[h & 0xFU];
    return name.substr(0, keep) + "~" + hash;
}

/// The part of every temporary's name of the output named `name` before the host.
std::string temporary_prefix(const std::string& name) { return "." + temporary_name_part(name) + ".tmp-"; }

/// The host part of a temporary's name: the host name's letters, digits and '_' (no '-', which
/// separates the parts), at most 32 of them; "host" when there is none.
std::string temporary_host() {
    std::string host;
#ifdef CELLFRAME_HAVE_PIDS
    char buf[256] = {};
    if (::gethostname(buf, sizeof buf - 1) == 0) {
        for (const char* c = buf; *c != '\0' && host.size() < 32; ++c) {
            if (ls_internal::is_word(*c)) host += *c;
        }
    }
#endif
    return host.empty() ? std::string("host") : host;
}

long long current_pid() {
#ifdef CELLFRAME_HAVE_PIDS
    return static_cast<long long>(::getpid());
#else
    return 0;
#endif
}

/// True when this process can tell that no process `pid` runs on this machine.
bool process_gone(long long pid) {
#ifdef CELLFRAME_HAVE_PIDS
    if (pid <= 0 || pid > 2147483647LL) return false;
    return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
#else
    (void)pid;
    return false;
#endif
}

bool only_chars(std::string_view s, bool (*pred)(char), std::size_t max_size) {
    if (s.empty() || s.size() > max_size) return false;
    for (char c : s) {
        if (!pred(c)) return false;
    }
    return true;
}

bool is_hex(char c) { return ls_internal::is_digit(c) || (c >= 'a' && c <= 'f'); }
bool is_digit_char(char c) { return ls_internal::is_digit(c); }
bool is_word_char(char c) { return ls_internal::is_word(c); }

/// Removes the temporaries a killed write of `out_path` left (the rule is write_ls's, ls.hpp).
/// Best effort: a file that cannot be examined or removed is left, and the write goes on.
void remove_stale_temporaries(const std::filesystem::path& dir, const std::filesystem::path& out_path) {
    namespace fs = std::filesystem;
    const std::string prefix = temporary_prefix(out_path.filename().string());
    const std::string host = temporary_host();
    const long long self = current_pid();
    std::error_code ec;
    fs::directory_iterator it(dir, ec);
    if (ec) return;
    const auto now = fs::file_time_type::clock::now();
    for (; it != fs::directory_iterator(); it.increment(ec)) {
        if (ec) return;
        const std::string name = it->path().filename().string();
        if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string_view rest = std::string_view(name).substr(prefix.size());
        // ".<name>.tmp-<hex>" (as earlier versions named them) or ".<name>.tmp-<host>-<pid>-<hex>"
        bool ours_dead = false;
        if (!only_chars(rest, is_hex, 16)) {
            const std::size_t a = rest.find('-');
            const std::size_t b = a == std::string_view::npos ? a : rest.find('-', a + 1);
            if (b == std::string_view::npos) continue;
            const std::string_view h = rest.substr(0, a);
            const std::string_view pid_text = rest.substr(a + 1, b - a - 1);
            const std::string_view random = rest.substr(b + 1);
            if (!only_chars(h, is_word_char, 32) || !only_chars(pid_text, is_digit_char, 10) ||
                !only_chars(random, is_hex, 16))
                continue;
            long long pid = 0;
            (void)std::from_chars(pid_text.data(), pid_text.data() + pid_text.size(), pid);
            ours_dead = h == host && pid != self && process_gone(pid);
        }
        std::error_code e;
        if (!fs::is_regular_file(it->symlink_status(e)) || e) continue;  // never a directory or a link
        const auto written = fs::last_write_time(it->path(), e);
        const bool old = !e && now - written > stale_temporary_age;
        if (ours_dead || old) fs::remove(it->path(), e);
    }
}

// ---- what is at the output name ----------------------------------------------------------------

const char* kind_name(std::filesystem::file_type t) noexcept {
    using std::filesystem::file_type;
    switch (t) {
        case file_type::regular: return "a regular file";
        case file_type::directory: return "a directory";
        case file_type::character: return "a character device";
        case file_type::block: return "a block device";
        case file_type::fifo: return "a FIFO (named pipe)";
        case file_type::socket: return "a socket";
        case file_type::symlink: return "a symbolic link";
        default: return "not a regular file";
    }
}

/// The permission bits of `p` as "0644".
std::string mode_text(const std::filesystem::path& p) {
    std::error_code ec;
    const auto perms = static_cast<unsigned>(std::filesystem::status(p, ec).permissions()) & 07777U;
    char buf[8];
    std::snprintf(buf, sizeof buf, "%04o", perms);
    return ec ? std::string("unknown") : std::string(buf);
}

/// " (through the symbolic link 'L')" when the output name is a link, else "".
std::string through(const OutputTarget& t) {
    if (t.link.empty()) return {};
    return detail::message(" (through the symbolic link '", t.link.string(), "')");
}

/// Puts the written temporary in place as `target` only if no file of that name exists at that
/// instant. Returns the error (std::errc::file_exists when one does).
std::error_code place_without_replace(const std::filesystem::path& tmp, const std::filesystem::path& target) {
    std::error_code ec;
#if defined(__linux__) && defined(RENAME_NOREPLACE)
    if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, target.c_str(), RENAME_NOREPLACE) == 0) return ec;
    const int e = errno;
    // a file system without RENAME_NOREPLACE (older kernels, some network file systems): link(2)
    if (e != EINVAL && e != ENOSYS && e != ENOTSUP && e != EOPNOTSUPP) return {e, std::generic_category()};
#endif
    std::filesystem::create_hard_link(tmp, target, ec);  // fails with EEXIST when the name exists
    if (ec) return ec;
    std::error_code e2;
    std::filesystem::remove(tmp, e2);  // the name stays with one link; a left temporary is stale later
    return ec;
}

#ifdef CELLFRAME_HAVE_POSIX_FILES
/// fsync of the directory holding a renamed or linked name, so that the name survives a power
/// loss. Returns 0 or the errno of a failed fsync; a directory that cannot be opened (no read
/// permission) or whose file system cannot sync directories is skipped.
int sync_directory(const std::filesystem::path& dir) {
    const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd < 0) return 0;
    int err = 0;
    if (::fsync(dfd) != 0 && errno != EINVAL && errno != ENOTSUP && errno != EOPNOTSUPP && errno != EBADF) err = errno;
    ::close(dfd);
    return err;
}
#endif

}  // namespace

OutputTarget inspect_output(const std::filesystem::path& out_path) {
    namespace fs = std::filesystem;
    OutputTarget t;
    fs::path p = out_path;
    std::error_code ec;
    fs::file_status st;
    for (int hops = 0;; ++hops) {
        st = fs::symlink_status(p, ec);
        if (ec && st.type() != fs::file_type::not_found) {
            detail::fail(ErrorCode::IoError, "cannot examine '", p.string(), "' to write '", out_path.string(),
                         "': ", ec.message(), "; check the path and its permissions");
        }
        if (st.type() != fs::file_type::symlink) break;
        if (hops == max_link_hops) {
            detail::fail(ErrorCode::IoError, "cannot write '", out_path.string(), "': it leads through more than ",
                         max_link_hops, " symbolic links (a loop?); give the name of the file itself");
        }
        const fs::path to = fs::read_symlink(p, ec);
        if (ec) {
            detail::fail(ErrorCode::IoError, "cannot read the symbolic link '", p.string(), "' to write '",
                         out_path.string(), "': ", ec.message());
        }
        if (t.link.empty()) t.link = out_path;
        p = to.is_absolute() ? to : p.parent_path() / to;
    }
    t.path = p;
    t.kind_name = kind_name(st.type());
    switch (st.type()) {
        case fs::file_type::not_found:
            t.kind = t.link.empty() ? OutputTarget::Kind::New : OutputTarget::Kind::DanglingLink;
            t.kind_name = t.link.empty() ? "nothing (a new name)" : "a symbolic link to a name that does not exist";
            break;
        case fs::file_type::regular: {
            t.kind = OutputTarget::Kind::Regular;
            t.hard_links = fs::hard_link_count(p, ec);
            if (ec) t.hard_links = 1;
            using fs::perms;
            const perms any_write = perms::owner_write | perms::group_write | perms::others_write;
            t.read_only = (st.permissions() & any_write) == perms::none;
#ifdef CELLFRAME_HAVE_POSIX_FILES
            // a write bit for others than this user only (a file of another user, mode 644)
            if (!t.read_only && ::faccessat(AT_FDCWD, p.c_str(), W_OK, AT_EACCESS) != 0 && errno == EACCES) {
                t.read_only = true;
            }
#endif
            break;
        }
        case fs::file_type::directory: t.kind = OutputTarget::Kind::Directory; break;
        default: t.kind = OutputTarget::Kind::Other; break;
    }
    return t;
}

namespace {

/// The write protocol of write_ls for any text; `program` (nullptr for write_text) adds the check
/// against overwriting its input and names its file in messages.
WriteResult write_atomically(const std::string& text, const std::filesystem::path& out_path,
                             const WriteOptions& options, const Program* program, std::string_view suggested_name) {
    namespace fs = std::filesystem;
    const OutputTarget target = inspect_output(out_path);
    const std::string shown = out_path.string();
    const std::string via = through(target);
    switch (target.kind) {
        case OutputTarget::Kind::Directory:
            // before the overwrite checks: a directory is never replaced, whatever the options allow
            detail::fail(ErrorCode::IoError, "cannot write '", shown, "'", via,
                         ": it is a directory; give a file name such as '",
                         (out_path / std::string(suggested_name)).string(), "'");
        case OutputTarget::Kind::Other:
            detail::fail(ErrorCode::IoError, "cannot write '", shown, "'", via, ": it is ", target.kind_name,
                         ", not a regular file; only a regular file or a new name is written, whatever the options "
                         "allow: give the name of a file");
        case OutputTarget::Kind::DanglingLink:
            detail::fail(ErrorCode::IoError, "cannot write '", shown, "': it is a symbolic link to '",
                         target.path.string(),
                         "', which does not exist; writing through it would create a file wherever the link points, "
                         "and replacing it would turn the link into a file: remove the link to write a new file of "
                         "that name, or give the name of the file to write");
        case OutputTarget::Kind::New:
        case OutputTarget::Kind::Regular: break;
    }
    const bool exists = target.kind == OutputTarget::Kind::Regular;
    if (program != nullptr && !program->source_path.empty() && !options.allow_overwrite_input) {
        bool same = false;
        std::error_code e1;
        std::error_code e2;
        if (exists && fs::exists(program->source_path, e1))
            same = fs::equivalent(program->source_path, out_path, e2) && !e2;
        if (!same) {
            const fs::path a = fs::weakly_canonical(program->source_path, e1);
            const fs::path b = fs::weakly_canonical(out_path, e2);
            same = !e1 && !e2 && a == b;
        }
        if (same) {
            detail::fail(ErrorCode::InvalidArgument, "'", shown,
                         "' is the file the program was read from: write to another file, or allow overwriting the "
                         "input explicitly (WriteOptions::allow_overwrite_input)");
        }
    }
    if (exists && !options.allow_overwrite_existing) {
        detail::fail(ErrorCode::InvalidArgument, "'", shown, "'", via,
                     " exists: choose another file or allow replacing it (WriteOptions::allow_overwrite_existing)");
    }
    if (exists && target.hard_links > 1) {
        // a rename gives this name a new file and leaves the other names with the old program;
        // writing into the file itself would not be atomic (a crash leaves it half written)
        detail::fail(ErrorCode::IoError, "cannot replace '", target.path.string(), "'", via, ": it has ",
                     target.hard_links,
                     " hard links (names of the same file), and replacing it would give only this "
                     "name the new program, the other names (",
                     target.hard_links - 1,
                     ") keeping the old one; write to another name, or remove the other links first (find / -xdev "
                     "-samefile '",
                     target.path.string(), "' lists them)");
    }
    if (exists && target.read_only && !options.allow_replace_read_only) {
        detail::fail(ErrorCode::InvalidArgument, "'", target.path.string(), "'", via, " is read-only (mode ",
                     mode_text(target.path),
                     "): it is not replaced unless that is allowed explicitly (WriteOptions::allow_replace_read_only); "
                     "it then keeps its mode");
    }
    const fs::path& dest = target.path;
    const fs::path dir = dest.has_parent_path() ? dest.parent_path() : fs::path(".");
    remove_stale_temporaries(dir, dest);
    std::random_device rd;
    std::mt19937_64 rng((static_cast<std::uint64_t>(rd()) << 32) ^ rd());
    const std::string tmp_prefix =
        temporary_prefix(dest.filename().string()) + temporary_host() + "-" + std::to_string(current_pid()) + "-";
    fs::path tmp;
    std::error_code ec;
    // the failure of a step after the temporary exists: it is removed, the target untouched
    const auto fail_written = [&](auto&&... what) {
        std::error_code e;
        fs::remove(tmp, e);
        detail::fail(ErrorCode::IoError, what..., "; the target was not changed");
    };
#ifdef CELLFRAME_HAVE_POSIX_FILES
    int fd = -1;
    int open_errno = 0;
    for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
        char hex[16];
        const auto r = std::to_chars(hex, hex + sizeof hex, rng(), 16);
        tmp = dir / (tmp_prefix + std::string(hex, r.ptr));
        fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        open_errno = errno;
        if (fd < 0 && open_errno != EEXIST) break;
    }
    if (fd < 0) {
        detail::fail(ErrorCode::IoError, "cannot create a temporary file in '", dir.string(), "' to write '", shown,
                     "': ", std::strerror(open_errno), "; check that the directory exists and is writable");
    }
    int err = 0;
    // in pieces of 1 MiB: one write(2) of a whole 22 MB program took 0.15-0.3 s of kernel time on
    // the machine of docs/performance.md, pieces of 1 MiB or less 0.01 s (the same bytes)
    constexpr std::size_t write_piece = std::size_t{1} << 20;
    for (std::size_t done = 0; done < text.size() && err == 0;) {
        const ssize_t n = ::write(fd, text.data() + done, std::min(write_piece, text.size() - done));
        if (n < 0) {
            if (errno != EINTR) err = errno;
        } else {
            done += static_cast<std::size_t>(n);
        }
    }
    if (err != 0) {
        ::close(fd);
        fail_written("writing '", shown, "' failed: ", std::strerror(err));
    }
    if (exists) {
        // the new file takes the replaced one's owner, group and mode (chown first: it clears
        // set-user-ID bits that fchmod then restores)
        struct stat old {};
        struct stat mine {};
        if (::stat(dest.c_str(), &old) != 0 || ::fstat(fd, &mine) != 0) {
            err = errno;
            ::close(fd);
            fail_written("cannot examine '", dest.string(), "' to keep its mode and owner: ", std::strerror(err));
        }
        if ((old.st_uid != mine.st_uid || old.st_gid != mine.st_gid) && ::fchown(fd, old.st_uid, old.st_gid) != 0) {
            err = errno;
            ::close(fd);
            fail_written("cannot replace '", dest.string(), "'", via, " keeping its owner: it belongs to user ",
                         static_cast<long long>(old.st_uid), " and group ", static_cast<long long>(old.st_gid),
                         ", and this process (user ", static_cast<long long>(::geteuid()),
                         ") may not give a file to them (", std::strerror(err),
                         "); replacing it would change its owner. Write it as its owner or as root, or write to "
                         "another name");
        }
        if (::fchmod(fd, old.st_mode & 07777) != 0) {
            err = errno;
            ::close(fd);
            fail_written("cannot give the new '", dest.string(), "' the mode of the old one: ", std::strerror(err));
        }
    }
    if (::fsync(fd) != 0) {
        err = errno;
        ::close(fd);
        fail_written("writing '", shown, "' failed: ", std::strerror(err));
    }
    if (::close(fd) != 0) fail_written("writing '", shown, "' failed: ", std::strerror(errno));
#else
    std::FILE* f = nullptr;
    int open_errno = 0;
    for (int attempt = 0; attempt < 100 && f == nullptr; ++attempt) {
        char hex[16];
        const auto r = std::to_chars(hex, hex + sizeof hex, rng(), 16);
        tmp = dir / (tmp_prefix + std::string(hex, r.ptr));
        f = std::fopen(tmp.string().c_str(), "wbx");
        open_errno = errno;
        if (f == nullptr && open_errno != EEXIST) break;
    }
    if (f == nullptr) {
        detail::fail(ErrorCode::IoError, "cannot create a temporary file in '", dir.string(), "' to write '", shown,
                     "': ", std::strerror(open_errno), "; check that the directory exists and is writable");
    }
    bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    int err = ok ? 0 : errno;
    ok = ok && std::fflush(f) == 0;
    if (!ok && err == 0) err = errno;
    if (std::fclose(f) != 0 && ok) {
        ok = false;
        err = errno;
    }
    if (!ok) fail_written("writing '", shown, "' failed: ", std::strerror(err));
    if (exists) {
        fs::permissions(tmp, fs::status(dest, ec).permissions(), ec);
        ec.clear();
    }
#endif
    if (options.allow_overwrite_existing) {
        // the name must still be what was checked: a device or directory put there meanwhile is
        // not replaced
        const fs::file_status now = fs::symlink_status(dest, ec);
        if (now.type() != fs::file_type::not_found && now.type() != fs::file_type::regular) {
            fail_written("cannot write '", shown, "'", via, ": it became ", kind_name(now.type()),
                         " while this write ran; only a regular file or a new name is written");
        }
        fs::rename(tmp, dest, ec);
        if (ec) {
            fail_written("cannot move the written file into place as '", dest.string(), "': ", ec.message());
        }
    } else {
        ec = place_without_replace(tmp, dest);
        if (ec == std::errc::file_exists) {
            std::error_code e;
            fs::remove(tmp, e);
            detail::fail(
                ErrorCode::InvalidArgument, "'", shown, "'", via,
                " exists: another program created it while this one was writing, and it was not "
                "replaced; choose another file or allow replacing it (WriteOptions::allow_overwrite_existing)");
        }
        if (ec) {
            fail_written("cannot create '", dest.string(), "' without replacing a file of that name: ", ec.message(),
                         " (this file system supports neither rename without replace nor hard links); write to "
                         "another file system, or allow replacing an existing file");
        }
    }
#ifdef CELLFRAME_HAVE_POSIX_FILES
    if (const int derr = sync_directory(dir); derr != 0) {
        detail::fail(ErrorCode::IoError, "'", dest.string(), "' was written, but syncing its directory '", dir.string(),
                     "' failed: ", std::strerror(derr), "; the new file may not survive a power loss");
    }
#endif
    return WriteResult{dest, target.link, exists};
}

}  // namespace

WriteResult write_ls(const Program& program, const std::filesystem::path& out_path, const WriteOptions& options) {
    const std::string text = to_ls_text(program);  // first: nothing is written if this throws
    return write_atomically(text, out_path, options, &program,
                            program.name.empty() ? std::string("PROG.LS") : program.name + ".LS");
}

WriteResult write_text(std::string_view text, const std::filesystem::path& out_path, const WriteOptions& options) {
    return write_atomically(std::string(text), out_path, options, nullptr, "FILE");
}

// ---- public: numbers -------------------------------------------------------------------------

std::string format_ls_number(double value) {
    std::string s;
    append_number(s, value);
    return s;
}

std::string format_ls_field(double value, std::size_t width) {
    std::string s;
    append_field(s, value, width);
    return s;
}

}  // namespace cellframe::fanuc
