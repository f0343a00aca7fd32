// Robot presets by name and robot model files (include/cellframe/kinematics/robot_file.hpp;
// schema: docs/kinematics.md, "Robot model file").
//
// The JSON reader here is the library's own, not nlohmann-json: the library depends on Eigen
// only (consumers of the installed package, and of add_subdirectory, need nothing else), and a
// model file is small and strict enough for ~350 lines: RFC 8259 values, positions of every value
// for the messages, duplicate keys refused (a JSON library keeps the last one silently), invalid
// UTF-8 refused, nesting limited.

#include "cellframe/kinematics/robot_file.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <system_error>
#include <tuple>
#include <type_traits>
#include <utility>

#include "cellframe/core/error.hpp"
#include "cellframe/core/tolerances.hpp"
#include "cellframe/kinematics/robots.hpp"

namespace cellframe {

namespace {

// ---- a small JSON reader -------------------------------------------------------------------------

/// One JSON value with the line and column (1-based, bytes) where it starts.
struct JsonValue {
    enum class Type { Null, Bool, Number, String, Array, Object };
    Type type = Type::Null;
    bool boolean = false;
    double number = 0.0;
    std::string text;               ///< a string's value, or a number as written in the file
    std::vector<std::string> keys;  ///< an object's keys, in file order (items holds the values)
    std::vector<JsonValue> items;   ///< an array's values, or an object's
    std::size_t line = 0, column = 0;

    [[nodiscard]] const JsonValue* find(std::string_view key) const {
        for (std::size_t i = 0; i < keys.size(); ++i) {
            if (keys[i] == key) return &items[i];
        }
        return nullptr;
    }
};

/// How deep arrays and objects may nest: a model file needs 3 levels; the limit keeps the
/// recursion of the reader far from the stack's end for any input.
constexpr int max_json_depth = 64;

/// Text as a short excerpt for messages: printable ASCII kept, everything else as \xNN, at most
/// 40 characters.
std::string excerpt(std::string_view s) {
    static constexpr char hex[] = "0123456789ABCDEF";
    std::string out;
    for (std::size_t i = 0; i < s.size() && i < 40; ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c >= 0x20 && c < 0x7F) {
            out += static_cast<char>(c);
        } else {
            out += "\\x";
            out += hex[c >> 4];
            out += hex[c & 0xF];
        }
    }
    if (s.size() > 40) out += "...";
    return out;
}

class JsonReader {
public:
    JsonReader(std::string_view text, std::string_view source) : s_(text), source_(source) {}

    JsonValue document() {
        if (s_.size() >= 3 && static_cast<unsigned char>(s_[0]) == 0xEF && static_cast<unsigned char>(s_[1]) == 0xBB &&
            static_cast<unsigned char>(s_[2]) == 0xBF) {
            pos_ = line_start_ = 3;  // a UTF-8 byte order mark, as some editors write it
        }
        skip_blanks();
        if (pos_ >= s_.size()) error("expected a JSON object ({ ... }), found an empty file");
        if (s_[pos_] != '{' && s_[pos_] != '[') {
            error("not a JSON document: a robot model file is one JSON object { ... }, found ", found(),
                  " (docs/kinematics.md, \"Robot model file\")");
        }
        JsonValue v = value(0);
        skip_blanks();
        if (pos_ < s_.size()) {
            error("expected the end of the file after the JSON object, found '", excerpt(s_.substr(pos_, 10)),
                  "': the file holds one object");
        }
        return v;
    }

private:
    template <typename... Args>
    [[noreturn]] void error(const Args&... args) const {
        detail::fail(ErrorCode::ParseError, source_, ":", line_, ":", pos_ - line_start_ + 1, ": ", args...);
    }

    void skip_blanks() {
        while (pos_ < s_.size()) {
            const char c = s_[pos_];
            if (c == '\n') {
                ++line_;
                line_start_ = ++pos_;
            } else if (c == ' ' || c == '\t' || c == '\r') {
                ++pos_;
            } else {
                break;
            }
        }
    }

    [[nodiscard]] std::string found() const {
        if (pos_ >= s_.size()) return "the end of the file";
        return "'" + excerpt(s_.substr(pos_, 1)) + "'";
    }

    bool literal(std::string_view word) {
        if (s_.substr(pos_, word.size()) != word) return false;
        pos_ += word.size();
        return true;
    }

    JsonValue value(int depth) {
        JsonValue v;
        v.line = line_;
        v.column = pos_ - line_start_ + 1;
        if (pos_ >= s_.size()) error("expected a value, found the end of the file: the file was cut short");
        const char c = s_[pos_];
        if (c == '{' || c == '[') {
            if (depth >= max_json_depth) {
                error("arrays and objects nest more than ", max_json_depth, " deep: this is not a robot model file");
            }
            return c == '{' ? object(std::move(v), depth + 1) : array(std::move(v), depth + 1);
        }
        if (c == '"') {
            v.type = JsonValue::Type::String;
            v.text = string();
            return v;
        }
        if (c == '-' || (c >= '0' && c <= '9')) return number(std::move(v));
        if (literal("true")) {
            v.type = JsonValue::Type::Bool;
            v.boolean = true;
            return v;
        }
        if (literal("false")) {
            v.type = JsonValue::Type::Bool;
            return v;
        }
        if (literal("null")) return v;
        error("expected a value (a number, a string, true, false, null, [ or {), found ", found());
    }

    JsonValue object(JsonValue v, int depth) {
        v.type = JsonValue::Type::Object;
        ++pos_;  // {
        skip_blanks();
        if (pos_ < s_.size() && s_[pos_] == '}') {
            ++pos_;
            return v;
        }
        while (true) {
            skip_blanks();
            if (pos_ >= s_.size() || s_[pos_] != '"') error("expected a key in double quotes, found ", found());
            const std::size_t key_line = line_, key_column = pos_ - line_start_ + 1;
            std::string key = string();
            if (const JsonValue* twice = v.find(key)) {
                detail::fail(ErrorCode::ParseError, source_, ":", key_line, ":", key_column, ": the key \"",
                             excerpt(key), "\" is given twice in this object (first at line ", twice->line,
                             "): keep one of them");
            }
            skip_blanks();
            if (pos_ >= s_.size() || s_[pos_] != ':')
                error("expected ':' after the key \"", excerpt(key), "\", found ", found());
            ++pos_;
            skip_blanks();
            v.keys.push_back(std::move(key));
            v.items.push_back(value(depth));
            skip_blanks();
            if (pos_ < s_.size() && s_[pos_] == ',') {
                ++pos_;
                continue;
            }
            if (pos_ < s_.size() && s_[pos_] == '}') {
                ++pos_;
                return v;
            }
            error("expected ',' or '}' in the object, found ", found());
        }
    }

    JsonValue array(JsonValue v, int depth) {
        v.type = JsonValue::Type::Array;
        ++pos_;  // [
        skip_blanks();
        if (pos_ < s_.size() && s_[pos_] == ']') {
            ++pos_;
            return v;
        }
        while (true) {
            skip_blanks();
            v.items.push_back(value(depth));
            skip_blanks();
            if (pos_ < s_.size() && s_[pos_] == ',') {
                ++pos_;
                continue;
            }
            if (pos_ < s_.size() && s_[pos_] == ']') {
                ++pos_;
                return v;
            }
            error("expected ',' or ']' in the array, found ", found());
        }
    }

    JsonValue number(JsonValue v) {
        const std::size_t begin = pos_;
        const auto digits = [&] {
            const std::size_t from = pos_;
            while (pos_ < s_.size() && s_[pos_] >= '0' && s_[pos_] <= '9') ++pos_;
            return pos_ - from;
        };
        if (s_[pos_] == '-') ++pos_;
        const std::size_t int_begin = pos_;
        const std::size_t n_int = digits();
        if (n_int == 0) error("expected a digit after '-', found ", found());
        if (n_int > 1 && s_[int_begin] == '0') {
            pos_ = int_begin;
            error("a number starts with 0 followed by digits (", excerpt(s_.substr(begin, pos_ - begin + n_int)),
                  "): JSON numbers have no leading zeros");
        }
        if (pos_ < s_.size() && s_[pos_] == '.') {
            ++pos_;
            if (digits() == 0) error("expected a digit after the decimal point, found ", found());
        }
        if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
            ++pos_;
            if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) ++pos_;
            if (digits() == 0) error("expected a digit in the exponent, found ", found());
        }
        v.type = JsonValue::Type::Number;
        v.text = std::string(s_.substr(begin, pos_ - begin));
        const auto [end, ec] = std::from_chars(v.text.data(), v.text.data() + v.text.size(), v.number);
        if (ec == std::errc::result_out_of_range || end != v.text.data() + v.text.size() || !std::isfinite(v.number)) {
            // std::from_chars reports an underflow (1e-400) as out of range too: read it as 0
            bool tiny = false;
            if (ec == std::errc::result_out_of_range) {
                const std::size_t e = v.text.find_first_of("eE");
                tiny = e != std::string::npos && v.text[e + 1] == '-';
            }
            if (!tiny) {
                detail::fail(ErrorCode::ParseError, source_, ":", v.line, ":", v.column, ": the number ",
                             excerpt(v.text), " is beyond the range of a double (about ±1.8e308)");
            }
            v.number = v.text[0] == '-' ? -0.0 : 0.0;
        }
        return v;
    }

    void append_utf8(std::string& out, unsigned cp) {
        if (cp < 0x80) {
            out += static_cast<char>(cp);
        } else if (cp < 0x800) {
            out += static_cast<char>(0xC0 | (cp >> 6));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        } else if (cp < 0x10000) {
            out += static_cast<char>(0xE0 | (cp >> 12));
            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        } else {
            out += static_cast<char>(0xF0 | (cp >> 18));
            out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        }
    }

    unsigned hex4() {
        unsigned cp = 0;
        for (int k = 0; k < 4; ++k, ++pos_) {
            const char c = pos_ < s_.size() ? s_[pos_] : '\0';
            const int d = c >= '0' && c <= '9'   ? c - '0'
                          : c >= 'a' && c <= 'f' ? c - 'a' + 10
                          : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                                 : -1;
            if (d < 0) error("expected 4 hexadecimal digits after \\u, found ", found());
            cp = cp * 16 + static_cast<unsigned>(d);
        }
        return cp;
    }

    /// The length of the UTF-8 sequence at pos_ (1..4), or 0 when it is not valid UTF-8.
    [[nodiscard]] std::size_t utf8_length() const {
        const auto b = [&](std::size_t k) {
            return static_cast<unsigned char>(pos_ + k < s_.size() ? s_[pos_ + k] : 0);
        };
        const unsigned char c = b(0);
        const auto cont = [&](std::size_t k) { return (b(k) & 0xC0) == 0x80; };
        if (c < 0x80) return 1;
        if (c >= 0xC2 && c <= 0xDF) return cont(1) ? 2 : 0;
        if (c >= 0xE0 && c <= 0xEF) {
            if (!cont(1) || !cont(2)) return 0;
            if (c == 0xE0 && b(1) < 0xA0) return 0;   // overlong
            if (c == 0xED && b(1) >= 0xA0) return 0;  // a surrogate
            return 3;
        }
        if (c >= 0xF0 && c <= 0xF4) {
            if (!cont(1) || !cont(2) || !cont(3)) return 0;
            if (c == 0xF0 && b(1) < 0x90) return 0;   // overlong
            if (c == 0xF4 && b(1) >= 0x90) return 0;  // beyond U+10FFFF
            return 4;
        }
        return 0;
    }

    std::string string() {
        ++pos_;  // "
        std::string out;
        while (true) {
            if (pos_ >= s_.size()) error("the string has no closing '\"': the file was cut short");
            const char c = s_[pos_];
            if (c == '"') {
                ++pos_;
                return out;
            }
            if (static_cast<unsigned char>(c) < 0x20) {
                error(c == '\n' ? "a line break inside a string (write \\n)"
                                : "a control character inside a string (write it as \\u00XX)");
            }
            if (c == '\\') {
                ++pos_;
                const char e = pos_ < s_.size() ? s_[pos_] : '\0';
                ++pos_;
                switch (e) {
                    case '"': out += '"'; break;
                    case '\\': out += '\\'; break;
                    case '/': out += '/'; break;
                    case 'b': out += '\b'; break;
                    case 'f': out += '\f'; break;
                    case 'n': out += '\n'; break;
                    case 'r': out += '\r'; break;
                    case 't': out += '\t'; break;
                    case 'u': {
                        unsigned cp = hex4();
                        if (cp >= 0xD800 && cp <= 0xDBFF) {
                            if (!literal("\\u")) error("a \\u escape of a high surrogate without its low surrogate");
                            const unsigned lo = hex4();
                            if (lo < 0xDC00 || lo > 0xDFFF)
                                error("a \\u escape of a high surrogate without its low surrogate");
                            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
                        } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
                            error("a \\u escape of a low surrogate without its high surrogate");
                        }
                        append_utf8(out, cp);
                        break;
                    }
                    default:
                        --pos_;
                        error("an unknown escape \\", excerpt(std::string_view(&e, e ? 1 : 0)),
                              " in a string (JSON knows \\\" \\\\ \\/ \\b \\f \\n \\r \\t \\uXXXX)");
                }
                continue;
            }
            const std::size_t n = utf8_length();
            if (n == 0) error("bytes that are not UTF-8 in a string: save the file as UTF-8");
            out.append(s_.substr(pos_, n));
            pos_ += n;
        }
    }

    std::string_view s_;
    std::string_view source_;
    std::size_t pos_ = 0;
    std::size_t line_ = 1;
    std::size_t line_start_ = 0;
};

// ---- the model file ------------------------------------------------------------------------------

/// What a value is, for messages: the number as written, the string quoted, "an array of 5
/// values", "an object".
std::string describe(const JsonValue& v) {
    switch (v.type) {
        case JsonValue::Type::Null: return "null";
        case JsonValue::Type::Bool: return v.boolean ? "true" : "false";
        case JsonValue::Type::Number: return excerpt(v.text);
        case JsonValue::Type::String: return "the string \"" + excerpt(v.text) + "\"";
        case JsonValue::Type::Array:
            return detail::message("an array of ", v.items.size(), v.items.size() == 1 ? " value" : " values");
        case JsonValue::Type::Object: return "an object";
    }
    return {};
}

/// Reads the fields of a model file, naming the field and its position in every refusal.
class ModelReader {
public:
    explicit ModelReader(std::string_view source) : source_(source) {}

    template <typename... Args>
    [[noreturn]] void bad(ErrorCode code, const JsonValue& v, std::string_view field, const Args&... args) const {
        detail::fail(code, source_, ":", v.line, ":", v.column, ": ", field, " ", args...,
                     " (docs/kinematics.md, \"Robot model file\")");
    }

    /// Refuses keys of `v` not in `allowed`.
    void only_keys(const JsonValue& v, std::initializer_list<const char*> allowed, std::string_view where) const {
        const std::string field = where.empty() ? std::string("the model") : std::string(where);
        if (v.type != JsonValue::Type::Object)
            bad(ErrorCode::ParseError, v, field, "must be an object, found ", describe(v));
        for (std::size_t i = 0; i < v.keys.size(); ++i) {
            const std::string& key = v.keys[i];
            if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
                std::string keys;
                for (const char* a : allowed) keys += (keys.empty() ? "" : ", ") + std::string(a);
                bad(ErrorCode::ParseError, v.items[i], field, "has the key \"", excerpt(key),
                    "\", which is not one of ", keys, ": check its spelling");
            }
        }
    }

    [[nodiscard]] double number(const JsonValue& v, const std::string& field, double limit, const char* unit) const {
        if (v.type != JsonValue::Type::Number) {
            bad(ErrorCode::ParseError, v, field, "must be a number (", unit, "), found ", describe(v));
        }
        if (!(std::abs(v.number) <= limit)) {
            bad(ErrorCode::OutOfRange, v, field, "is ", excerpt(v.text), ", beyond the plausible ±", limit, " ", unit,
                ": check the value and its unit");
        }
        return v.number;
    }

    template <std::size_t N>
    [[nodiscard]] std::array<double, N> numbers(const JsonValue& v, const std::string& field, double limit,
                                                const char* unit) const {
        if (v.type != JsonValue::Type::Array || v.items.size() != N) {
            bad(ErrorCode::ParseError, v, field, "must be an array of ", N, " numbers (", unit, "), found ",
                describe(v));
        }
        std::array<double, N> out{};
        for (std::size_t i = 0; i < N; ++i)
            out[i] = number(v.items[i], detail::message(field, "[", i, "]"), limit, unit);
        return out;
    }

    [[nodiscard]] bool boolean(const JsonValue& v, std::string_view field) const {
        if (v.type != JsonValue::Type::Bool)
            bad(ErrorCode::ParseError, v, field, "must be true or false, found ", describe(v));
        return v.boolean;
    }

    [[nodiscard]] const std::string& string(const JsonValue& v, std::string_view field) const {
        if (v.type != JsonValue::Type::String)
            bad(ErrorCode::ParseError, v, field, "must be a string, found ", describe(v));
        return v.text;
    }

    /// An integer in [lo, hi] written without a fraction or exponent.
    [[nodiscard]] int integer(const JsonValue& v, const std::string& field, int lo, int hi,
                              std::string_view what) const {
        const bool is_int = v.type == JsonValue::Type::Number && v.text.find_first_of(".eE") == std::string::npos;
        if (!is_int) bad(ErrorCode::ParseError, v, field, "must be an integer (", what, "), found ", describe(v));
        if (!(v.number >= lo && v.number <= hi)) bad(ErrorCode::InvalidArgument, v, field, "is ", v.text, ": ", what);
        return static_cast<int>(v.number);
    }

private:
    std::string_view source_;
};

std::string preset_names() {
    std::string s;
    for (const auto& p : robot_presets()) s += (s.empty() ? "" : ", ") + std::string(p.name);
    return s;
}

std::optional<Robot> find_preset(std::string_view name) {
    for (const auto& p : robot_presets()) {
        if (name == p.name || name == p.long_name) return p.make();
    }
    return std::nullopt;
}

/// The stem of a source name: "dir/cell3.json" → "cell3".
std::string stem_of(std::string_view source) {
    std::size_t from = source.find_last_of("/\\");
    from = from == std::string_view::npos ? 0 : from + 1;
    std::string_view s = source.substr(from);
    if (const std::size_t dot = s.rfind('.'); dot != std::string_view::npos && dot > 0) s = s.substr(0, dot);
    return std::string(s.empty() ? source : s);
}

// ---- the writer ----------------------------------------------------------------------------------

/// The shortest decimal that reads back to the same double ("330", "-140.43", "1e-05").
std::string json_number(double v) {
    std::array<char, 32> buf{};
    const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    return std::string(buf.data(), r.ptr);
}

std::string json_string(std::string_view s) {
    static constexpr char hex[] = "0123456789abcdef";
    std::string out = "\"";
    for (const char c : s) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (u < 0x20 || u == 0x7F) {
            out += "\\u00";
            out += hex[u >> 4];
            out += hex[u & 0xF];
        } else {
            out += c;
        }
    }
    return out + "\"";
}

template <typename T, std::size_t N>
std::string json_list(const std::array<T, N>& a) {
    std::string out = "[";
    for (std::size_t i = 0; i < N; ++i) {
        if (i > 0) out += ", ";
        if constexpr (std::is_integral_v<T>) {
            out += std::to_string(a[i]);
        } else {
            out += json_number(a[i]);
        }
    }
    return out + "]";
}

}  // namespace

const std::vector<RobotPreset>& robot_presets() {
    static const std::vector<RobotPreset> all = {
        {"lrmate200id", "fanuc_lrmate_200id", &robots::fanuc_lrmate_200id},
        {"m10ia", "fanuc_m10ia", &robots::fanuc_m10ia},
        {"r2000ic165f", "fanuc_r2000ic_165f", &robots::fanuc_r2000ic_165f},
    };
    return all;
}

Robot robot_preset(std::string_view name) {
    if (auto p = find_preset(name)) return *p;
    std::string names;
    for (const auto& p : robot_presets()) {
        names += (names.empty() ? "" : ", ") + std::string(p.name) + " (" + p.long_name + ")";
    }
    detail::fail(ErrorCode::NotFound, "there is no robot preset '", excerpt(name), "': the presets are ", names);
}

Robot robot_from_json(std::string_view text, std::string_view source) {
    const JsonValue j = JsonReader(text, source).document();
    const ModelReader r(source);
    r.only_keys(j,
                {"format", "version", "preset", "name", "geometry", "mapping", "limits", "max_speed_deg_s",
                 "max_accel_deg_s2", "base_T_foot", "config"},
                "");
    if (const JsonValue* f = j.find("format"); f && r.string(*f, "format") != robot_file_format) {
        r.bad(ErrorCode::InvalidArgument, *f, "format", "is \"", excerpt(f->text), "\": a robot model file has \"",
              robot_file_format, "\" (or no format)");
    }
    if (const JsonValue* v = j.find("version")) {
        (void)r.integer(*v, "version", robot_file_version, robot_file_version,
                        detail::message("this cellframe reads version ", robot_file_version, " of the model file"));
    }
    constexpr double len = tol::max_length_mm, ang = tol::max_angle_deg;
    RobotModel m;
    const JsonValue* preset = j.find("preset");
    const JsonValue* geometry = j.find("geometry");
    if (preset != nullptr) {
        const std::string& name = r.string(*preset, "preset");
        const auto p = find_preset(name);
        if (!p)
            r.bad(ErrorCode::ParseError, *preset, "preset", "is \"", excerpt(name), "\", not one of ", preset_names());
        m = p->model();
    } else {
        // the FANUC conventions of the presets (kinematics/robots.hpp)
        m.mapping.offset_deg = {0.0, 0.0, 90.0, 0.0, 0.0, 180.0};
        m.mapping.sign = {1, 1, -1, -1, -1, -1};
        m.mapping.j2_j3_coupled = true;
        if (geometry == nullptr) {
            detail::fail(ErrorCode::ParseError, source, ":", j.line, ":", j.column,
                         ": the model has neither \"preset\" nor \"geometry\": give the OPW geometry (a1, a2, b, c1, ",
                         "c2, c3, c4 in mm), or start from a preset (", preset_names(),
                         ") (docs/kinematics.md, \"Robot model file\")");
        }
    }
    if (const JsonValue* v = j.find("name")) {
        m.name = r.string(*v, "name");
    } else if (preset == nullptr) {
        m.name = stem_of(source);
    }
    if (geometry != nullptr) {
        r.only_keys(*geometry, {"a1", "a2", "b", "c1", "c2", "c3", "c4"}, "geometry");
        for (const auto& [key, field] :
             std::initializer_list<std::pair<const char*, double*>>{{"a1", &m.geometry.a1},
                                                                    {"a2", &m.geometry.a2},
                                                                    {"b", &m.geometry.b},
                                                                    {"c1", &m.geometry.c1},
                                                                    {"c2", &m.geometry.c2},
                                                                    {"c3", &m.geometry.c3},
                                                                    {"c4", &m.geometry.c4}}) {
            if (const JsonValue* v = geometry->find(key)) {
                *field = r.number(*v, std::string("geometry.") + key, len, "mm");
            } else if (preset == nullptr) {
                r.bad(ErrorCode::ParseError, *geometry, "geometry", "lacks \"", key,
                      "\" (mm): without a \"preset\" all of a1, a2, b, c1, c2, c3, c4 are needed");
            }
        }
        if (const JsonValue* v = geometry->find("c2"); v && !(m.geometry.c2 > 0.0)) {
            r.bad(ErrorCode::InvalidArgument, *v, "geometry.c2", "is ", v->text,
                  ": the upper arm length (J2 to J3) must be positive, mm");
        }
    }
    if (const JsonValue* g = j.find("mapping")) {
        r.only_keys(*g, {"offset_deg", "sign", "j2_j3_coupled"}, "mapping");
        if (const JsonValue* v = g->find("offset_deg"))
            m.mapping.offset_deg = r.numbers<6>(*v, "mapping.offset_deg", ang, "deg");
        if (const JsonValue* v = g->find("sign")) {
            if (v->type != JsonValue::Type::Array || v->items.size() != 6) {
                r.bad(ErrorCode::ParseError, *v, "mapping.sign", "must be an array of 6 signs (1 or -1), found ",
                      describe(*v));
            }
            for (std::size_t i = 0; i < 6; ++i) {
                const JsonValue& s = v->items[i];
                const std::string field = detail::message("mapping.sign[", i, "]");
                if (s.type != JsonValue::Type::Number || (s.number != 1.0 && s.number != -1.0)) {
                    r.bad(s.type == JsonValue::Type::Number ? ErrorCode::InvalidArgument : ErrorCode::ParseError, s,
                          field, "is ", describe(s), ": a joint's sign is 1 or -1 (the sense of J", i + 1,
                          " relative to the model angle)");
                }
                m.mapping.sign[i] = s.number > 0 ? 1 : -1;
            }
        }
        if (const JsonValue* v = g->find("j2_j3_coupled"))
            m.mapping.j2_j3_coupled = r.boolean(*v, "mapping.j2_j3_coupled");
    }
    if (const JsonValue* g = j.find("limits")) {
        r.only_keys(*g, {"min_deg", "max_deg"}, "limits");
        if (const JsonValue* v = g->find("min_deg")) m.limits.min_deg = r.numbers<6>(*v, "limits.min_deg", ang, "deg");
        if (const JsonValue* v = g->find("max_deg")) m.limits.max_deg = r.numbers<6>(*v, "limits.max_deg", ang, "deg");
        for (std::size_t i = 0; i < 6; ++i) {
            if (m.limits.min_deg[i] > m.limits.max_deg[i]) {
                const JsonValue* v = g->find("max_deg");
                const JsonValue& at = v ? v->items[i] : g->find("min_deg")->items[i];
                r.bad(ErrorCode::InvalidArgument, at,
                      detail::message(v ? "limits.max_deg[" : "limits.min_deg[", i, "]"), "gives J", i + 1,
                      " the limits ", m.limits.min_deg[i], " to ", m.limits.max_deg[i],
                      " deg: the lower limit must not exceed the upper");
            }
        }
    }
    for (const auto& [key, field, unit] : std::initializer_list<std::tuple<const char*, Joints*, const char*>>{
             {"max_speed_deg_s", &m.max_speed_deg_s, "deg/s"}, {"max_accel_deg_s2", &m.max_accel_deg_s2, "deg/s^2"}}) {
        const JsonValue* v = j.find(key);
        if (v == nullptr) continue;
        *field = r.numbers<6>(*v, key, ang, unit);
        for (std::size_t i = 0; i < 6; ++i) {
            if (!((*field)[i] > 0.0)) {
                r.bad(ErrorCode::InvalidArgument, v->items[i], detail::message(key, "[", i, "]"), "is ",
                      v->items[i].text, ": J", i + 1, "'s maximum must be positive, ", unit);
            }
        }
    }
    if (const JsonValue* v = j.find("base_T_foot")) {
        if (v->type != JsonValue::Type::Array || v->items.size() != 6) {
            r.bad(ErrorCode::ParseError, *v, "base_T_foot",
                  "must be an array of 6 numbers X, Y, Z (mm), W, P, R (deg), found ", describe(*v));
        }
        Xyzwpr x;
        double* f[6] = {&x.x, &x.y, &x.z, &x.w, &x.p, &x.r};
        for (std::size_t i = 0; i < 6; ++i) {
            *f[i] =
                r.number(v->items[i], detail::message("base_T_foot[", i, "]"), i < 3 ? len : ang, i < 3 ? "mm" : "deg");
        }
        m.base_T_foot = Pose::from_xyzwpr(x);
    } else if (preset == nullptr || geometry != nullptr) {
        m.base_T_foot = Pose::from_translation(Eigen::Vector3d(0.0, 0.0, -m.geometry.c1));  // FANUC: base at J2 height
    }
    if (const JsonValue* g = j.find("config")) {
        r.only_keys(*g, {"turn_joints", "flip_when_j5_positive"}, "config");
        if (const JsonValue* v = g->find("turn_joints")) {
            if (v->type != JsonValue::Type::Array || v->items.size() != 3) {
                r.bad(ErrorCode::ParseError, *v, "config.turn_joints",
                      "must be an array of 3 joint numbers (FANUC: [1, 4, 6]), found ", describe(*v));
            }
            for (std::size_t i = 0; i < 3; ++i) {
                const std::string field = detail::message("config.turn_joints[", i, "]");
                const int k = r.integer(v->items[i], field, 1, 6,
                                        "the joints whose turns CONFIG holds are numbered 1 to 6 (FANUC: [1, 4, 6])");
                for (std::size_t e = 0; e < i; ++e) {
                    if (m.config_convention.turn_joints[e] == k - 1) {
                        r.bad(ErrorCode::InvalidArgument, v->items[i], field, "is ", k, ", as config.turn_joints[", e,
                              "]: the three turn numbers belong to three joints");
                    }
                }
                m.config_convention.turn_joints[i] = k - 1;
            }
        }
        if (const JsonValue* v = g->find("flip_when_j5_positive")) {
            m.config_convention.flip_when_j5_positive = r.boolean(*v, "config.flip_when_j5_positive");
        }
    }
    try {
        return Robot(std::move(m));
    } catch (const Error& e) {
        throw Error(e.code(), std::string(source) + ": " + e.what());
    }
}

Robot read_robot_file(const std::filesystem::path& path) {
    const std::string name = path.string();
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) {
        detail::fail(ErrorCode::IoError, "cannot read the robot model file '", name,
                     "': it does not exist; check the path");
    }
    if (std::filesystem::is_directory(status)) {
        detail::fail(ErrorCode::IoError, "cannot read the robot model file '", name, "': it is a directory");
    }
    const bool regular = std::filesystem::is_regular_file(status);
    if (regular) {
        const std::uintmax_t size = std::filesystem::file_size(path, ec);
        if (!ec && size > max_robot_file_bytes) {
            detail::fail(ErrorCode::ResourceLimit, "cannot read the robot model file '", name, "': it holds ", size,
                         " bytes, and a model file is read up to ", max_robot_file_bytes,
                         " bytes (a model is about 1 KB): check that this is the model file you mean");
        }
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        detail::fail(ErrorCode::IoError, "cannot open the robot model file '", name,
                     "' for reading: ", std::strerror(errno), "; check the path and the permissions");
    }
    std::string text;
    std::array<char, 4096> block{};
    while (in) {
        in.read(block.data(), static_cast<std::streamsize>(block.size()));
        const auto n = static_cast<std::size_t>(in.gcount());
        if (n > max_robot_file_bytes - text.size()) {
            detail::fail(ErrorCode::ResourceLimit, "cannot read the robot model file '", name, "': it gives more than ",
                         max_robot_file_bytes,
                         " bytes (a model is about 1 KB): check that this is the model file you mean");
        }
        text.append(block.data(), n);
    }
    if (in.bad())
        detail::fail(ErrorCode::IoError, "reading the robot model file '", name, "' failed: ", std::strerror(errno));
    return robot_from_json(text, name);
}

std::string robot_to_json(const RobotModel& m) {
    const Xyzwpr f = m.base_T_foot.xyzwpr();
    std::array<int, 3> turn{};
    for (std::size_t i = 0; i < 3; ++i) turn[i] = m.config_convention.turn_joints[i] + 1;
    const OpwGeometry& g = m.geometry;
    std::string s = "{\n";
    s += "  \"format\": " + json_string(robot_file_format) + ",\n";
    s += "  \"version\": " + std::to_string(robot_file_version) + ",\n";
    s += "  \"name\": " + json_string(m.name) + ",\n";
    s += "  \"geometry\": {\"a1\": " + json_number(g.a1) + ", \"a2\": " + json_number(g.a2) +
         ", \"b\": " + json_number(g.b) + ", \"c1\": " + json_number(g.c1) + ", \"c2\": " + json_number(g.c2) +
         ", \"c3\": " + json_number(g.c3) + ", \"c4\": " + json_number(g.c4) + "},\n";
    s += "  \"mapping\": {\n";
    s += "    \"offset_deg\": " + json_list(m.mapping.offset_deg) + ",\n";
    s += "    \"sign\": " + json_list(m.mapping.sign) + ",\n";
    s += std::string("    \"j2_j3_coupled\": ") + (m.mapping.j2_j3_coupled ? "true" : "false") + "\n  },\n";
    s += "  \"limits\": {\n";
    s += "    \"min_deg\": " + json_list(m.limits.min_deg) + ",\n";
    s += "    \"max_deg\": " + json_list(m.limits.max_deg) + "\n  },\n";
    s += "  \"max_speed_deg_s\": " + json_list(m.max_speed_deg_s) + ",\n";
    s += "  \"max_accel_deg_s2\": " + json_list(m.max_accel_deg_s2) + ",\n";
    s += "  \"base_T_foot\": " + json_list(std::array<double, 6>{f.x, f.y, f.z, f.w, f.p, f.r}) + ",\n";
    s += "  \"config\": {\"turn_joints\": " + json_list(turn) +
         ", \"flip_when_j5_positive\": " + (m.config_convention.flip_when_j5_positive ? "true" : "false") + "}\n";
    return s + "}\n";
}

Robot load_robot(std::string_view name_or_path) {
    if (auto p = find_preset(name_or_path)) return *p;
    const std::filesystem::path path{std::string(name_or_path)};
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        detail::fail(ErrorCode::NotFound, "'", excerpt(name_or_path), "' is neither a robot preset (", preset_names(),
                     ") nor an existing robot model file: check the name or the path");
    }
    return read_robot_file(path);
}

}  // namespace cellframe
