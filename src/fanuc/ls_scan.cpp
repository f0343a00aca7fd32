// .LS text scanning (src/fanuc/ls_internal.hpp): the cold parts — locating and describing what
// was found where the reader expected something else — and the whole-text line searches.

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>

#include "cellframe/core/error.hpp"
#include "ls_internal.hpp"

namespace cellframe::fanuc::ls_internal {

std::string quote_excerpt(std::string_view s) {
    std::string out = "'";
    std::size_t n = 0;
    for (char ch : s) {
        if (ch == '\r' || ch == '\n') break;
        if (n == 24) {
            out += "...";
            break;
        }
        const auto u = static_cast<unsigned char>(ch);
        if (u < 0x20 || u == 0x7f) {
            static constexpr char hex[] = "0123456789ABCDEF";
            out += "\\x";
            out += hex[u >> 4];
            out += hex[u & 15];
        } else {
            out += ch;
        }
        ++n;
    }
    return out + "'";
}

std::string describe_found(std::string_view rest) {
    if (rest.empty()) return "the end of the file";
    if (rest.front() == '\r' || rest.front() == '\n') return "the end of the line";
    return quote_excerpt(rest);
}

void parse_fail(std::string_view name, std::size_t line, std::size_t column, std::string_view expected,
                std::string_view found, std::string_view hint) {
    detail::fail(ErrorCode::ParseError, name, ":", line, ":", column, ": expected ", expected, ", found ", found,
                 hint.empty() ? "" : "; ", hint);
}

void parse_fail_cause(std::string_view name, std::size_t line, std::size_t column, std::string_view cause) {
    detail::fail(ErrorCode::ParseError, name, ":", line, ":", column, ": ", cause);
}

namespace {

/// Number of '\n' bytes in `s`, eight at a time (std::count took a byte per step).
std::size_t count_lf(std::string_view s) noexcept {
    constexpr std::uint64_t ones = 0x0101010101010101ULL;
    constexpr std::uint64_t low7 = 0x7F7F7F7F7F7F7F7FULL;
    std::size_t n = 0;
    std::size_t i = 0;
    for (; i + 8 <= s.size(); i += 8) {
        std::uint64_t w = 0;
        std::memcpy(&w, s.data() + i, 8);
        const std::uint64_t x = w ^ (ones * '\n');  // a zero byte where s has '\n'
        // the high bit of each byte set when that byte of x is not zero (no carries between bytes)
        const std::uint64_t nonzero = ((x & low7) + low7) | x;
        // one bit per '\n' at the top of its byte; the multiplication sums the eight bytes
        n += static_cast<std::size_t>((((~nonzero & ~low7) >> 7) * ones) >> 56);
    }
    for (; i < s.size(); ++i) n += s[i] == '\n' ? 1 : 0;
    return n;
}

}  // namespace

std::size_t count_line_ends(std::string_view s) noexcept {
    std::size_t n = count_lf(s);
    for (std::size_t k = s.find('\r'); k != std::string_view::npos; k = s.find('\r', k + 1)) {
        if (k + 1 >= s.size() || s[k + 1] != '\n') ++n;
    }
    return n;
}

std::size_t find_end_header(std::string_view text, std::size_t from) noexcept {
    for (std::size_t k = text.find("/END", from); k != std::string_view::npos; k = text.find("/END", k + 4)) {
        if (k != 0 && text[k - 1] != '\n' && text[k - 1] != '\r') continue;
        std::size_t e = k + 4;
        while (e < text.size() && is_blank(text[e])) ++e;
        if (e == text.size() || text[e] == '\n' || text[e] == '\r') return k;
    }
    return std::string_view::npos;
}

// ---- PosCursor: errors ---------------------------------------------------------------------------

std::string PosCursor::found_at(std::size_t p) const {
    if (p >= end_) return "/END";
    std::size_t e = p;
    while (e < end_ && src_[e] != '\r' && src_[e] != '\n') ++e;
    return describe_found(src_.substr(p, e - p + (e < end_ ? 1 : 0)));
}

void PosCursor::fail_at(const Mark& m, std::string_view expected, std::string_view hint) const {
    parse_fail(name_, m.line, m.pos - m.line_start + 1, expected, found_at(m.pos), hint);
}

void PosCursor::fail(std::string_view expected, std::string_view hint) const {
    parse_fail(name_, line_, pos_ - line_start_ + 1, expected, found(), hint);
}

void PosCursor::fail_at(std::size_t line, std::size_t column, std::string_view expected, std::string_view found_text,
                        std::string_view hint) const {
    parse_fail(name_, line, column, expected, found_text, hint);
}

void PosCursor::fail_cause(std::string_view cause) const {
    parse_fail_cause(name_, line_, pos_ - line_start_ + 1, cause);
}

void PosCursor::fail_cause_at(std::size_t line, std::size_t column, std::string_view cause) const {
    parse_fail_cause(name_, line, column, cause);
}

bool parse_ls_number(std::string_view s, double& out) noexcept {
    if (parse_number(s, out)) return true;
    // [sign] digits [. digits] (e|E) [sign] digits, at least one mantissa digit
    std::size_t i = 0;
    bool neg = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) neg = s[i++] == '-';
    const std::size_t mantissa = i;
    std::size_t digits = 0;
    while (i < s.size() && is_digit(s[i])) ++i, ++digits;
    if (i < s.size() && s[i] == '.') {
        ++i;
        while (i < s.size() && is_digit(s[i])) ++i, ++digits;
    }
    if (digits == 0 || i == s.size() || (s[i] != 'e' && s[i] != 'E')) return false;
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    const std::size_t exp_digits = i;
    while (i < s.size() && is_digit(s[i])) ++i;
    if (i == exp_digits || i != s.size()) return false;
    double v = 0.0;
    const auto [p, ec] = std::from_chars(s.data() + mantissa, s.data() + s.size(), v, std::chars_format::scientific);
    if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) return false;
    out = neg ? -v : v;
    return true;
}

}  // namespace cellframe::fanuc::ls_internal
