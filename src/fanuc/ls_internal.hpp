#pragma once
// Internal to the .LS module (src/fanuc/ls_*.cpp; not installed): what its stages share.
//
//   ls_scan.cpp   text scanning: characters, physical lines and their ends, tokens, numbers, and
//                 where an error is ("name:line:column: expected ..., found ...")
//   ls_read.cpp   parse_ls / read_ls: sections, /ATTR, /MN, /POS into the Program
//   ls_write.cpp  to_ls_text / write_ls, the /POS number format
//   ls_query.cpp  lookups, /ATTR helpers, /MN facts, the summary, the point conversions
//   ls_edit.cpp   selections, edit_points and the edits built on it
//
// The scanning helpers the reader calls for every byte, line or value are defined inline here
// (the library is built without link-time optimisation: a call into another file for each
// character would show in bench_fanuc_ls); the cold parts (error messages) are in ls_scan.cpp.

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

#include "cellframe/fanuc/ls.hpp"

namespace cellframe::fanuc::ls_internal {

// ---- characters (ls_scan) ----------------------------------------------------------------------

constexpr bool is_blank(char c) noexcept { return c == ' ' || c == '\t'; }
constexpr bool is_ws(char c) noexcept { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
constexpr bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }
constexpr bool is_alpha(char c) noexcept { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }
constexpr bool is_word(char c) noexcept { return is_alpha(c) || is_digit(c) || c == '_'; }
constexpr char upper(char c) noexcept { return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c; }

/// ASCII case-insensitive equality.
inline bool iequals(std::string_view a, std::string_view b) noexcept {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (upper(a[i]) != upper(b[i])) return false;
    }
    return true;
}

/// `s` without leading and trailing blanks and line ends.
inline std::string_view trim(std::string_view s) noexcept {
    while (!s.empty() && is_ws(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_ws(s.back())) s.remove_suffix(1);
    return s;
}

/// `s` without trailing blanks and line ends.
inline std::string_view trim_right(std::string_view s) noexcept {
    while (!s.empty() && is_ws(s.back())) s.remove_suffix(1);
    return s;
}

// ---- numbers (ls_scan) -------------------------------------------------------------------------

/// Parses a non-negative decimal integer (no sign); nullopt when `s` is not one or overflows an
/// int (the result of std::from_chars, digit by digit: this runs for every number of /MN and /POS).
inline std::optional<int> parse_uint(std::string_view s) noexcept {
    if (s.empty()) return std::nullopt;
    long long v = 0;
    for (char c : s) {
        if (!is_digit(c)) return std::nullopt;
        v = v * 10 + (c - '0');
        if (v > std::numeric_limits<int>::max()) return std::nullopt;
    }
    return static_cast<int>(v);
}

/// Parses a /POS value: an optional sign, digits with at most one '.', no exponent ("550.000",
/// "-.063", "12"). False (and `out` untouched) for anything else or a value that overflows.
///
/// The digits form an integer m and k of them follow the '.': the value is m / 10^k. When m is
/// below 2^53 and k at most 22 both are exact doubles and the division is correctly rounded, so the
/// result is the double nearest the decimal, as std::from_chars gives it (which the rest uses).
inline bool parse_number(std::string_view s, double& out) noexcept {
    if (s.empty()) return false;
    bool neg = false;
    if (s.front() == '+' || s.front() == '-') {
        neg = s.front() == '-';
        s.remove_prefix(1);
    }
    bool dot = false;
    std::size_t digits = 0;
    std::size_t fraction = 0;
    std::uint64_t m = 0;
    for (char ch : s) {
        if (is_digit(ch)) {
            if (++digits <= 19) m = m * 10 + static_cast<std::uint64_t>(ch - '0');
            if (dot) ++fraction;
        } else if (ch == '.' && !dot) {
            dot = true;
        } else {
            return false;
        }
    }
    if (digits == 0) return false;
    static constexpr double pow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                       1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    double v = 0.0;
    if (digits <= 19 && m <= (std::uint64_t{1} << 53) && fraction <= 22) {
        v = static_cast<double>(m) / pow10[fraction];
    } else {
        auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::fixed);
        if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) return false;
    }
    out = neg ? -v : v;
    return true;
}

// ---- where an error is (ls_scan) ---------------------------------------------------------------

/// Up to 24 bytes of `s` for an error message, quoted, non-printable bytes as \xNN.
[[nodiscard]] std::string quote_excerpt(std::string_view s);

/// What is at the start of `rest` (the remainder of the line), for "found ..." in messages.
[[nodiscard]] std::string describe_found(std::string_view rest);

/// Throws Error(ParseError) "name:line:column: expected <expected>, found <found>[; <hint>]".
[[noreturn]] void parse_fail(std::string_view name, std::size_t line, std::size_t column, std::string_view expected,
                             std::string_view found, std::string_view hint = {});

/// Throws Error(ParseError) "name:line:column: <cause>", for damage the reader can name (a decimal
/// comma, a file cut short, a point without "};", a point defined twice).
[[noreturn]] void parse_fail_cause(std::string_view name, std::size_t line, std::size_t column, std::string_view cause);

// ---- physical lines (ls_scan) ------------------------------------------------------------------

/// One physical line of the text: its bytes, its end of line, where it starts.
struct RawLine {
    std::string_view text;
    std::string_view eol;    ///< "\r\n", "\n", "\r" or "" (a last line without one)
    std::size_t offset = 0;  ///< of the first byte of the line
    std::size_t number = 0;  ///< 1-based
};

/// Splits a text into physical lines; a line ends at LF, CRLF or a lone CR.
class LineScanner {
public:
    explicit LineScanner(std::string_view text) : text_(text) {}
    bool next(RawLine& line) {
        if (pos_ >= text_.size()) return false;
        const std::size_t start = pos_;
        const std::size_t n = text_.size();
        const char* base = text_.data();
        // the line ends at the first '\n' or '\r' (memchr: this runs over every byte outside /POS)
        const void* lf_ptr = std::memchr(base + start, '\n', n - start);
        const std::size_t lf =
            lf_ptr != nullptr ? static_cast<std::size_t>(static_cast<const char*>(lf_ptr) - base) : n;
        const void* cr_ptr = std::memchr(base + start, '\r', lf - start);
        const std::size_t i =
            cr_ptr != nullptr ? static_cast<std::size_t>(static_cast<const char*>(cr_ptr) - base) : lf;
        std::size_t eol_len = 0;
        if (i < n) eol_len = (text_[i] == '\r' && i + 1 < n && text_[i + 1] == '\n') ? 2 : 1;
        line.text = text_.substr(start, i - start);
        line.eol = text_.substr(i, eol_len);
        line.offset = start;
        line.number = ++number_;
        pos_ = i + eol_len;
        return true;
    }
    [[nodiscard]] std::size_t lines_read() const noexcept { return number_; }
    /// Continues at `offset` (a line start), `lines` lines further on.
    void skip_to(std::size_t offset, std::size_t lines) noexcept {
        pos_ = offset;
        number_ += lines;
    }

private:
    std::string_view text_;
    std::size_t pos_ = 0;
    std::size_t number_ = 0;
};

/// Number of line ends (LF, CRLF or a lone CR) in `s`.
[[nodiscard]] std::size_t count_line_ends(std::string_view s) noexcept;

/// Offset of the "/END" header line at or after `from`, or npos.
[[nodiscard]] std::size_t find_end_header(std::string_view text, std::size_t from) noexcept;

// ---- tokens (ls_scan) --------------------------------------------------------------------------

/// Finds the ']' matching the '[' at s[open]; npos when it does not close.
inline std::size_t matching_bracket(std::string_view s, std::size_t open) noexcept {
    int depth = 0;
    for (std::size_t i = open; i < s.size(); ++i) {
        if (s[i] == '[') ++depth;
        if (s[i] == ']' && --depth == 0) return i;
    }
    return std::string_view::npos;
}

/// A cursor over the bytes of /POS with line and column, for the /POS parser and its messages.
class PosCursor {
public:
    PosCursor(std::string_view src, std::size_t begin, std::size_t end, std::size_t first_line, std::string_view name)
        : src_(src), data_(src.data()), pos_(begin), end_(end), line_(first_line), line_start_(begin), name_(name) {}

    [[nodiscard]] bool at_end() const noexcept { return pos_ >= end_; }
    [[nodiscard]] char peek(std::size_t k = 0) const noexcept { return pos_ + k < end_ ? data_[pos_ + k] : '\0'; }
    [[nodiscard]] std::size_t pos() const noexcept { return pos_; }
    [[nodiscard]] std::size_t line() const noexcept { return line_; }
    [[nodiscard]] std::size_t line_start() const noexcept { return line_start_; }
    [[nodiscard]] std::size_t column() const noexcept { return pos_ - line_start_ + 1; }
    [[nodiscard]] std::string_view slice(std::size_t a, std::size_t b) const noexcept { return {data_ + a, b - a}; }
    /// Offset of the next `what` at or after `from` inside the section, or npos.
    [[nodiscard]] std::size_t find(std::string_view what, std::size_t from) const noexcept {
        return src_.substr(0, end_).find(what, from);
    }

    // The loops below work on locals: the compiler cannot keep a member in a register across the
    // byte reads (a char may alias it), and these run for every byte of /POS.
    void advance() noexcept {
        const char c = data_[pos_++];
        if (c == '\n' || (c == '\r' && !(pos_ < end_ && data_[pos_] == '\n'))) {
            ++line_;
            line_start_ = pos_;
        }
    }
    void skip_blanks() noexcept {
        const char* d = data_;
        const std::size_t e = end_;
        std::size_t p = pos_;
        while (p < e && is_blank(d[p])) ++p;
        pos_ = p;
    }
    /// Blanks and line ends (counted as advance() counts them).
    void skip_ws() noexcept {
        const char* d = data_;
        const std::size_t e = end_;
        std::size_t p = pos_;
        while (p < e) {
            const char c = d[p];
            if (is_blank(c)) {
                ++p;
            } else if (c == '\n' || c == '\r') {
                ++p;
                if (c == '\r' && p < e && d[p] == '\n') ++p;
                ++line_;
                line_start_ = p;
            } else {
                break;
            }
        }
        pos_ = p;
    }
    /// The number of bytes from the cursor for which `pred` holds (it must be false for line ends
    /// and '\0'), to pass to skip_in_line.
    template <class Pred>
    [[nodiscard]] std::size_t span(Pred pred) const noexcept {
        const char* d = data_;
        const std::size_t e = end_;
        std::size_t p = pos_;
        while (p < e && pred(d[p])) ++p;
        return p - pos_;
    }
    /// Moves over `n` bytes of the current line (none of them a line end).
    void skip_in_line(std::size_t n) noexcept { pos_ += n; }
    /// Consumes trailing blanks and one line end when only blanks remain on the line.
    void finish_line() noexcept {
        std::size_t p = pos_;
        while (p < end_ && is_blank(data_[p])) ++p;
        if (p >= end_) {
            pos_ = p;
            return;
        }
        if (data_[p] == '\r' || data_[p] == '\n') {
            pos_ = p;
            advance();
            if (data_[pos_ - 1] == '\r' && pos_ < end_ && data_[pos_] == '\n') advance();
        }
    }
    bool accept(char c) noexcept {
        if (pos_ < end_ && data_[pos_] == c) {
            advance();
            return true;
        }
        return false;
    }
    void expect(char c, std::string_view what, std::string_view hint = {}) {
        if (!accept(c)) fail(what, hint);
    }
    std::string_view word() noexcept {
        const char* d = data_;
        const std::size_t e = end_;
        const std::size_t a = pos_;
        std::size_t p = a;
        while (p < e && is_word(d[p])) ++p;
        pos_ = p;
        return {d + a, p - a};
    }

    /// Where the cursor is, to report an error there later.
    struct Mark {
        std::size_t pos, line, line_start;
    };
    [[nodiscard]] Mark mark() const noexcept { return {pos_, line_, line_start_}; }

    /// What is at offset p, for "found ..." ("/END" at the end of the section).
    [[nodiscard]] std::string found_at(std::size_t p) const;
    [[nodiscard]] std::string found() const { return found_at(pos_); }
    /// Throws Error(ParseError) at the mark, at the cursor, or at a given line and column.
    [[noreturn]] void fail_at(const Mark& m, std::string_view expected, std::string_view hint = {}) const;
    [[noreturn]] void fail(std::string_view expected, std::string_view hint = {}) const;
    [[noreturn]] void fail_at(std::size_t line, std::size_t column, std::string_view expected,
                              std::string_view found_text, std::string_view hint = {}) const;
    /// Throws Error(ParseError) "name:line:column: <cause>" at the cursor or at a given place.
    [[noreturn]] void fail_cause(std::string_view cause) const;
    [[noreturn]] void fail_cause_at(std::size_t line, std::size_t column, std::string_view cause) const;
    /// The bytes from the cursor to the end of the section.
    [[nodiscard]] std::string_view rest() const noexcept { return {data_ + pos_, end_ - pos_}; }

private:
    std::string_view src_;
    const char* data_;  ///< src_.data()
    std::size_t pos_;
    std::size_t end_;
    std::size_t line_;
    std::size_t line_start_;
    std::string_view name_;
};

/// What an axis name of /POS names.
enum class AxisKind { Cartesian, Joint, Extended };

struct AxisName {
    AxisKind kind;
    int index;      ///< 0..5 for X Y Z W P R; 1..9 joints; 1..3 extended
    bool prefixed;  ///< RX..RR
};

/// The axis a /POS name such as "X", "RW", "J4" or "E2" names; nullopt for any other word.
inline std::optional<AxisName> axis_name(std::string_view w) noexcept {
    static constexpr std::string_view cart = "XYZWPR";
    if (w.size() == 1) {
        const auto k = cart.find(w[0]);
        if (k != std::string_view::npos) return AxisName{AxisKind::Cartesian, static_cast<int>(k), false};
    }
    if (w.size() == 2 && w[0] == 'R') {
        const auto k = cart.find(w[1]);
        if (k != std::string_view::npos) return AxisName{AxisKind::Cartesian, static_cast<int>(k), true};
    }
    if (w.size() == 2 && (w[0] == 'J' || w[0] == 'E') && w[1] >= '1' && w[1] <= '9') {
        const int n = w[1] - '0';
        if (w[0] == 'J') return AxisName{AxisKind::Joint, n, false};
        if (n <= 3) return AxisName{AxisKind::Extended, n, false};
    }
    return std::nullopt;
}

// ---- shared by the writer and the edits (ls_write) ---------------------------------------------

/// True when the two value sets would be written identically (same frames, CONFIG, kind and
/// every value printing the same with 3 decimals).
[[nodiscard]] bool prints_same(const GroupValues& a, const GroupValues& b);

/// How one number of /POS was written: plain ("550.000", "-.000", "12.50", "7") with `decimals`
/// digits after the point, or in exponent notation ("-4.710107e-01") with `decimals` digits after
/// the mantissa's point, the exponent letter as found, a '+' before a non-negative exponent or
/// not, and at least `exp_digits` exponent digits.
struct NumberFormat {
    std::uint8_t decimals = 3;
    bool point = true;  ///< a '.' is written (plain "7" has none)
    bool exponent = false;
    char exp_letter = 'e';
    bool exp_plus = true;
    std::uint8_t exp_digits = 2;
};

/// The format of a number token as the reader accepted it (parse_ls_number).
[[nodiscard]] NumberFormat number_format(std::string_view token) noexcept;

/// Parses a /POS number: parse_number, or a decimal with an exponent ("0.000000e+00",
/// "-4.710107E-01"). False for anything else.
[[nodiscard]] bool parse_ls_number(std::string_view s, double& out) noexcept;

/// True when a and b print the same in format f (every value that rounds to zero prints as zero,
/// whatever its sign). Throws as the writer for a value that cannot be written.
[[nodiscard]] bool prints_same_in(double a, double b, const NumberFormat& f);

/// prints_same for the new values `nv` of a group and the group g as read: every value compared
/// in the format of its token in g.raw (3 decimals for a group not read from a file), so that
/// Unchanged means that the writer writes the same text.
[[nodiscard]] bool prints_same_as_written(const GroupValues& nv, const PositionGroup& g);

/// prints_same_xyzwpr for new X Y Z W P R of g, in the formats of g's tokens.
[[nodiscard]] bool prints_same_xyzwpr_as_written(const Xyzwpr& v, const PositionGroup& g);

/// prints_same for two groups that differ in X Y Z W P R only: every value not flagged in
/// `untaught` prints the same (and throws as prints_same for a value that cannot be written).
[[nodiscard]] bool prints_same_xyzwpr(const Xyzwpr& a, const Xyzwpr& b, const std::array<bool, 6>& untaught);

}  // namespace cellframe::fanuc::ls_internal
