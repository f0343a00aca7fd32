// Shared pieces of the `cellframe` command-line tool (see common.hpp).

#include "common.hpp"

#include <cellframe/core/format.hpp>
#include <cellframe/core/tolerances.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <fstream>
#include <optional>
#include <system_error>

namespace cellframe::cli {

namespace {

bool is_separator(char c) { return c == ',' || c == ' ' || c == '\t'; }

/// Parses one number with from_chars (locale independent); a leading '+' is accepted.
std::optional<double> to_number(std::string_view s) {
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    if (s.empty()) return std::nullopt;
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::string quoted(std::string_view s) { return "\"" + std::string(s) + "\""; }

}  // namespace

// ---- plausibility of number options -------------------------------------------------------------

CLI::Validator plausible_number(double limit, std::string_view unit, std::string_view limit_name, bool allow_negative) {
    return CLI::Validator(
        [limit, unit = std::string(unit), limit_name = std::string(limit_name),
         allow_negative](std::string& text) -> std::string {
            const auto v = to_number(text);
            if (!v) return message("'", printable(text), "' is not a finite number");
            if (*v < 0.0 && !allow_negative) return message(printable(text), " ", unit, ": it must not be negative");
            if (!(std::abs(*v) <= limit)) {
                return message(printable(text), " ", unit, " is beyond the plausibility limit of ±", limit, " ", unit,
                               " (", limit_name, "): check the value and its unit (", unit, ")");
            }
            return std::string();
        },
        "", "PLAUSIBLE");
}

// ---- terminal safety ---------------------------------------------------------------------------

namespace {

/// The length of the valid UTF-8 sequence at text[i] (1 for ASCII), or 0 when it is not one
/// (overlong forms, surrogates and values above U+10FFFF are not valid).
std::size_t utf8_length(std::string_view text, std::size_t i) {
    const auto b = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned c = b(i);
    std::size_t n = 0;
    unsigned lo = 0x80, hi = 0xBF;  // the range of the second byte
    if (c < 0x80) return 1;
    if (c >= 0xC2 && c <= 0xDF) {
        n = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
        n = 3;
        if (c == 0xE0) lo = 0xA0;
        if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
        n = 4;
        if (c == 0xF0) lo = 0x90;
        if (c == 0xF4) hi = 0x8F;
    } else {
        return 0;
    }
    if (i + n > text.size() || b(i + 1) < lo || b(i + 1) > hi) return 0;
    for (std::size_t k = 2; k < n; ++k) {
        if ((b(i + k) & 0xC0U) != 0x80U) return 0;
    }
    return n;
}

void append_hex(std::string& out, const char* prefix, unsigned value, int digits) {
    static constexpr char hex[] = "0123456789ABCDEF";
    out += prefix;
    for (int d = digits - 1; d >= 0; --d) out += hex[(value >> (4 * d)) & 15U];
}

}  // namespace

std::string printable(std::string_view text, bool keep_line_breaks) {
    const auto plain = [](char ch) {
        const auto c = static_cast<unsigned char>(ch);
        return c >= 0x20 && c < 0x7F;
    };
    if (std::all_of(text.begin(), text.end(), plain)) return std::string(text);  // the common case
    bool valid = true;
    for (std::size_t i = 0; i < text.size() && valid;) {
        const std::size_t n = utf8_length(text, i);
        valid = n > 0;
        i += n;
    }
    std::string out;
    out.reserve(text.size() + 16);
    for (std::size_t i = 0; i < text.size();) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c < 0x80) {
            if (c == '\n' && keep_line_breaks) {
                out += '\n';
            } else if (c < 0x20 || c == 0x7F) {
                append_hex(out, "\\x", c, 2);
            } else {
                out += static_cast<char>(c);
            }
            ++i;
            continue;
        }
        // a code point: a whole UTF-8 sequence, or one ISO-8859-1 byte
        const std::size_t n = valid ? utf8_length(text, i) : 1;
        const auto cont = [&](std::size_t k) { return static_cast<unsigned char>(text[i + k]) & 0x3FU; };
        const unsigned cp = !valid   ? c
                            : n == 2 ? ((c & 0x1FU) << 6) | cont(1)
                            : n == 3 ? ((c & 0x0FU) << 12) | (cont(1) << 6) | cont(2)
                                     : 0x10000U;
        // C1 controls act on terminals; bidirectional controls (U+202A..U+202E, U+2066..U+2069)
        // reorder the text shown around them: both escaped
        if ((cp >= 0x80 && cp <= 0x9F) || (cp >= 0x202A && cp <= 0x202E) || (cp >= 0x2066 && cp <= 0x2069)) {
            append_hex(out, "\\u", cp, 4);
        } else if (valid) {
            out.append(text.substr(i, n));
        } else {
            out += static_cast<char>(0xC0U | (c >> 6));
            out += static_cast<char>(0x80U | (c & 0x3FU));
        }
        i += n;
    }
    return out;
}

// ---- usage errors -------------------------------------------------------------------------------

namespace {

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

std::string_view without_dashes(std::string_view s) {
    while (!s.empty() && s.front() == '-') s.remove_prefix(1);
    return s;
}

/// The commands from the root to the deepest one parsed.
std::vector<const CLI::App*> command_chain(const CLI::App& root) {
    std::vector<const CLI::App*> chain{&root};
    while (!chain.back()->get_subcommands().empty()) chain.push_back(chain.back()->get_subcommands().front());
    return chain;
}

std::string path_of(const CLI::App* app) {
    std::string path;
    for (; app != nullptr; app = app->get_parent()) path = app->get_name() + (path.empty() ? "" : " ") + path;
    return path;
}

/// "-x" or "--xyz" (not "-5", "-.5": negative numbers are values).
bool looks_like_option(std::string_view arg) {
    if (arg.size() < 2 || arg[0] != '-') return false;
    const char c = arg[1];
    return c == '-' ? arg.size() > 2 : (lower(c) >= 'a' && lower(c) <= 'z');
}

/// "'--offset'", "'--offset' or '--old-frame'", "'a', 'b' or 'c'".
std::string quoted_choices(const std::vector<std::string>& names) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
        out += "'" + names[i] + "'";
    }
    return out;
}

std::vector<std::string> long_option_names(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::Option* opt : app.get_options()) {
        for (const auto& n : opt->get_lnames()) names.push_back("--" + n);
    }
    return names;
}

std::vector<std::string> subcommand_names(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands({})) {
        if (!sub->get_name().empty()) names.push_back(sub->get_name());
    }
    return names;
}

std::string unknown_option_text(const CLI::App& app, const std::string& arg) {
    const std::string name = arg.substr(0, arg.find('='));
    std::vector<std::string> near;
    if (name.rfind("--", 0) == 0) near = similar_names(name, long_option_names(app));
    if (!near.empty()) return "unknown option '" + name + "' (did you mean " + quoted_choices(near) + "?)";
    return "unknown option '" + name + "': '" + path_of(&app) + "' has no such option";
}

/// The message for the first argument no command of the chain took, or "".
std::string unknown_argument_text(const CLI::App& root) {
    for (const CLI::App* app : command_chain(root)) {
        const std::vector<std::string> left = app->remaining(false);
        if (left.empty()) continue;
        const bool has_commands = !subcommand_names(*app).empty();
        if (has_commands && !looks_like_option(left.front())) {
            const std::vector<std::string> near = similar_names(left.front(), subcommand_names(*app));
            if (!near.empty())
                return "unknown command '" + left.front() + "' (did you mean " + quoted_choices(near) + "?)";
            std::string all;
            for (const auto& n : subcommand_names(*app)) all += (all.empty() ? "" : ", ") + n;
            return "unknown command '" + left.front() + "': the commands of '" + path_of(app) + "' are " + all;
        }
        // a leaf command: a misspelt option explains what follows it (its value), so it comes first
        for (const auto& arg : left) {
            if (looks_like_option(arg)) return unknown_option_text(*app, arg);
        }
        if (app->get_allow_extras()) continue;  // its extra values are its own (convert's numbers)
        std::string takes;
        for (const CLI::Option* opt : app->get_options()) {
            if (opt->get_positional()) takes += (takes.empty() ? "" : " ") + opt->get_name(true);
        }
        return "unexpected argument '" + left.front() + "': '" + path_of(app) + "' takes " +
               (takes.empty() ? std::string("options only") : "one " + takes);
    }
    return {};
}

/// "FILE" or "--new-tool X,Y,Z,W,P,R".
std::string option_display(const CLI::Option& opt) {
    if (opt.get_positional()) return opt.get_name(true);
    std::string s = opt.get_lnames().empty() ? opt.get_name() : "--" + opt.get_lnames().front();
    const std::string type = opt.get_type_name();
    if (opt.get_expected() > 0 && !type.empty()) s += " " + type;
    return s;
}

std::string lower_first(std::string s) {
    if (s.size() > 1 && s[0] >= 'A' && s[0] <= 'Z' && !(s[1] >= 'A' && s[1] <= 'Z')) s[0] = lower(s[0]);
    return s;
}

/// The option of the chain (deepest first) whose name starts `text`, e.g. "--offset: 1 required".
const CLI::Option* option_named_in(const std::vector<const CLI::App*>& chain, const std::string& text) {
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
        for (const CLI::Option* opt : (*it)->get_options()) {
            for (const auto& n : opt->get_lnames()) {
                const std::string full = "--" + n;
                if (text.rfind(full, 0) == 0 &&
                    (text.size() == full.size() || text[full.size()] == ':' || text[full.size()] == ' ')) {
                    return opt;
                }
            }
            const std::string pos = opt->get_positional() ? opt->get_name(true) : "";
            if (!pos.empty() && text.rfind(pos, 0) == 0) return opt;
        }
    }
    return nullptr;
}

}  // namespace

std::string command_path(const CLI::App& root) { return path_of(command_chain(root).back()); }

std::size_t edit_distance(std::string_view a, std::string_view b) {
    // optimal string alignment (restricted Damerau-Levenshtein), three rows
    const std::size_t n = b.size();
    std::vector<std::size_t> prev2(n + 1), prev(n + 1), cur(n + 1);
    for (std::size_t j = 0; j <= n; ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= n; ++j) {
            const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
            if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1])) {
                cur[j] = std::min(cur[j], prev2[j - 2] + 1);
            }
        }
        std::swap(prev2, prev);
        std::swap(prev, cur);
    }
    return prev[n];
}

std::vector<std::string> similar_names(std::string_view typed, const std::vector<std::string>& candidates) {
    const std::string_view word = without_dashes(typed);
    if (word.empty()) return {};
    const std::size_t limit = word.size() <= 3 ? 1 : 2;
    std::size_t best = limit + 1;
    std::vector<std::string> out;
    for (const auto& c : candidates) {
        const std::size_t d = edit_distance(word, without_dashes(c));
        if (d < best) {
            best = d;
            out.clear();
        }
        if (d == best && std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
    }
    if (!out.empty() || word.size() < 3) return out;
    for (const auto& c : candidates) {
        const std::string_view cw = without_dashes(c);
        if (cw.size() > word.size() && edit_distance(cw.substr(0, word.size()), word) == 0) out.push_back(c);
    }
    if (out.size() != 1) out.clear();
    return out;
}

std::string usage_error_text(const CLI::App& root, const CLI::ParseError& error) {
    if (std::string unknown = unknown_argument_text(root); !unknown.empty()) return unknown;
    const std::vector<const CLI::App*> chain = command_chain(root);
    const std::string what = error.what();
    if (dynamic_cast<const CLI::RequiredError*>(&error) != nullptr) {
        for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
            for (const CLI::Option* opt : (*it)->get_options()) {
                if (opt->get_required() && opt->count() == 0) {
                    return "missing " + option_display(*opt) + ": " + lower_first(opt->get_description());
                }
            }
        }
    }
    if (dynamic_cast<const CLI::ArgumentMismatch*>(&error) != nullptr) {
        if (const CLI::Option* opt = option_named_in(chain, what); opt != nullptr && opt->get_expected() > 0) {
            return option_display(*opt) + ": the value is missing (" + lower_first(opt->get_description()) + ")";
        }
    }
    if (dynamic_cast<const CLI::ConversionError*>(&error) != nullptr) {
        // CLI11: "Could not convert: --uframe = abc"
        const std::string head = "Could not convert: ";
        const auto eq = what.find(" = ");
        if (what.rfind(head, 0) == 0 && eq != std::string::npos) {
            const std::string name = what.substr(head.size(), eq - head.size());
            const std::string value = what.substr(eq + 3);
            const CLI::Option* opt = option_named_in(chain, name);
            const bool whole = opt != nullptr && opt->get_type_name() == "N";
            return name + ": '" + value + "' is not " + (whole ? "a whole number" : "a valid value") +
                   (opt != nullptr ? " (" + lower_first(opt->get_description()) + ")" : "");
        }
    }
    return what;
}

std::string unknown_extra_option(const CLI::App& root) {
    for (const CLI::App* app : command_chain(root)) {
        if (!app->get_allow_extras()) continue;
        for (const auto& arg : app->remaining(false)) {
            if (looks_like_option(arg)) return unknown_option_text(*app, arg);
        }
    }
    return {};
}

// ---- option values ------------------------------------------------------------------------------

std::vector<double> parse_number_list(std::string_view text, std::string_view what) {
    std::vector<double> out;
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
        if (i >= text.size()) break;
        std::size_t j = i;
        while (j < text.size() && !is_separator(text[j])) ++j;
        const std::string_view field = text.substr(i, j - i);
        if (field.empty()) {
            throw UsageError(message(what, ": empty value at character ", i + 1, " of ", quoted(text),
                                     ": separate the numbers by one comma"));
        }
        const auto v = to_number(field);
        if (!v) {
            throw UsageError(message(what, ": ", quoted(field), " in ", quoted(text),
                                     " is not a finite number (use a decimal point, e.g. -0.5)"));
        }
        out.push_back(*v);
        i = j;
        while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
        if (i < text.size() && text[i] == ',') {
            ++i;
            std::size_t k = i;
            while (k < text.size() && (text[k] == ' ' || text[k] == '\t')) ++k;
            if (k >= text.size() || text[k] == ',') {
                throw UsageError(message(what, ": empty value after the comma at character ", i, " of ", quoted(text),
                                         ": give a number between every two commas"));
            }
        }
    }
    return out;
}

Pose parse_xyzwpr_option(std::string_view text, std::string_view option) {
    const std::vector<double> v = parse_number_list(text, option);
    if (v.size() != 6) {
        throw UsageError(
            message(option, " expects 6 numbers X,Y,Z,W,P,R (mm, deg), got ", v.size(), " in ", quoted(text)));
    }
    for (std::size_t i = 0; i < 6; ++i) {  // the library's plausibility limits, as a usage error
        const double limit = i < 3 ? tol::max_length_mm : tol::max_angle_deg;
        if (std::abs(v[i]) > limit) {
            throw UsageError(message(option, ": ", "XYZWPR"[i], " = ", v[i], " in ", quoted(text), " is beyond ±",
                                     limit, i < 3 ? " mm" : " deg",
                                     " (the plausibility limit): check the value and its unit"));
        }
    }
    return Pose::from_xyzwpr({v[0], v[1], v[2], v[3], v[4], v[5]});
}

std::pair<int, Pose> parse_numbered_pose_option(std::string_view text, std::string_view option, int lowest, int highest,
                                                std::string_view why) {
    const auto eq = text.find('=');
    if (eq == std::string_view::npos) {
        throw UsageError(message(option, " expects N=X,Y,Z,W,P,R (frame number, then mm and deg), got ", quoted(text)));
    }
    const std::string_view number_text = text.substr(0, eq);
    int n = 0;
    const auto [ptr, ec] = std::from_chars(number_text.data(), number_text.data() + number_text.size(), n);
    if (ec != std::errc() || ptr != number_text.data() + number_text.size()) {
        throw UsageError(
            message(option, ": ", quoted(number_text), " before '=' in ", quoted(text), " is not a frame number"));
    }
    if (n < lowest || n > highest) {
        throw UsageError(message(option, ": frame number ", n, " in ", quoted(text), " is outside ", lowest, "..",
                                 highest, why.empty() ? "" : ": ", why));
    }
    return {n, parse_xyzwpr_option(text.substr(eq + 1), option)};
}

std::vector<int> parse_int_list(std::string_view text, std::string_view option, int lowest, int highest) {
    std::vector<int> out;
    for (double v : parse_number_list(text, option)) {
        if (v != std::floor(v) || v < lowest || v > highest) {
            throw UsageError(
                message(option, ": ", v, " in ", quoted(text), " is not a whole number in ", lowest, "..", highest));
        }
        out.push_back(static_cast<int>(v));
    }
    if (out.empty()) throw UsageError(message(option, " got an empty list: give at least one number"));
    return out;
}

// ---- CSV input ---------------------------------------------------------------------------------

namespace {

/// The field as it may be printed: control bytes and bytes above 0x7E as \xNN, at most 40 characters.
std::string printable_field(std::string_view s) {
    std::string out;
    for (std::size_t i = 0; i < s.size() && i < 40; ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c < 0x20 || c > 0x7E) {
            static constexpr char hex[] = "0123456789ABCDEF";
            out += "\\x";
            out += hex[c >> 4];
            out += hex[c & 0xF];
        } else {
            out += static_cast<char>(c);
        }
    }
    if (s.size() > 40) out += "...";
    return out;
}

struct CsvColumns {
    CsvKind kind;
    std::vector<std::string_view> names;
};

/// The headers read (without the optional label column), in the order they are tried.
const std::vector<CsvColumns>& csv_headers() {
    static const std::vector<CsvColumns> headers = {
        {CsvKind::Point, {"x", "y", "z"}},
        {CsvKind::Point, {"mx", "my", "mz"}},
        {CsvKind::Pose, {"x", "y", "z", "w", "p", "r"}},
        {CsvKind::PointPair, {"fx", "fy", "fz", "mx", "my", "mz"}},
        {CsvKind::JointsPoint, {"j1", "j2", "j3", "j4", "j5", "j6", "mx", "my", "mz"}},
        {CsvKind::JointsLength, {"j1", "j2", "j3", "j4", "j5", "j6", "length"}},
        {CsvKind::GridDot, {"u", "v", "vx", "vy"}},
        {CsvKind::GridTouch, {"vx", "vy", "x", "y", "z"}},
        {CsvKind::JointsTargetPoint, {"j1", "j2", "j3", "j4", "j5", "j6", "target", "mx", "my", "mz"}},
        {CsvKind::JointsTargetLength, {"j1", "j2", "j3", "j4", "j5", "j6", "target", "length"}},
    };
    return headers;
}

std::size_t csv_kind_columns(CsvKind kind) {
    switch (kind) {
        case CsvKind::Point: return 3;
        case CsvKind::JointsPoint: return 9;
        case CsvKind::JointsLength: return 7;
        case CsvKind::GridDot: return 4;
        case CsvKind::GridTouch: return 5;
        case CsvKind::JointsTargetPoint: return 10;
        case CsvKind::JointsTargetLength: return 8;
        case CsvKind::Pose:
        case CsvKind::PointPair: return 6;
    }
    return 6;
}

std::string csv_header_text(CsvKind kind) {
    switch (kind) {
        case CsvKind::Point: return "name,x,y,z";
        case CsvKind::Pose: return "name,x,y,z,w,p,r";
        case CsvKind::PointPair: return "name,fx,fy,fz,mx,my,mz";
        case CsvKind::JointsPoint: return "name,j1,j2,j3,j4,j5,j6,mx,my,mz";
        case CsvKind::JointsLength: return "name,j1,j2,j3,j4,j5,j6,length";
        case CsvKind::GridDot: return "name,u,v,vx,vy";
        case CsvKind::GridTouch: return "name,vx,vy,x,y,z";
        case CsvKind::JointsTargetPoint: return "name,j1,j2,j3,j4,j5,j6,target,mx,my,mz";
        case CsvKind::JointsTargetLength: return "name,j1,j2,j3,j4,j5,j6,target,length";
    }
    return {};
}

std::string lowered_trimmed(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    std::string out(s);
    for (char& c : out) c = lower(c);
    return out;
}

/// What `what` takes, for messages: "points x,y,z (mm) or poses x,y,z,w,p,r (mm, deg)".
std::string csv_layouts_text(const std::vector<CsvLayout>& layouts) {
    std::string out;
    for (std::size_t k = 0; k < layouts.size(); ++k) {
        if (k > 0) out += k + 1 == layouts.size() ? " or " : ", ";
        out += csv_kind_text(layouts[k].kind);
    }
    return out;
}

}  // namespace

std::string csv_kind_text(CsvKind kind) {
    switch (kind) {
        case CsvKind::Point: return "points x,y,z (mm)";
        case CsvKind::Pose: return "poses x,y,z,w,p,r (mm, deg)";
        case CsvKind::PointPair:
            return "point pairs fx,fy,fz,mx,my,mz (a point in the frame or fixture, then as measured in R; mm)";
        case CsvKind::JointsPoint:
            return "measured positions j1,...,j6,mx,my,mz (joints in deg, the target as the device measured it in mm)";
        case CsvKind::JointsLength: return "cable lengths j1,...,j6,length (joints in deg, the cable reading in mm)";
        case CsvKind::GridDot: return "grid dots u,v,vx,vy (pixels, then the dot on the sheet in Vis; mm)";
        case CsvKind::GridTouch:
            return "grid touches vx,vy,x,y,z (the dot on the sheet in Vis, then the pointer tip in R; mm)";
        case CsvKind::JointsTargetPoint:
            return "measured positions of several targets j1,...,j6,target,mx,my,mz (joints in deg, the target's "
                   "number 1, 2, ..., the target as the device measured it in mm)";
        case CsvKind::JointsTargetLength:
            return "cable lengths to several targets j1,...,j6,target,length (joints in deg, the target's number, "
                   "the cable reading in mm)";
    }
    return {};
}

CsvFile read_csv(const std::filesystem::path& path, const std::vector<CsvLayout>& layouts, std::string_view what,
                 std::string_view columns_help, const CsvLimits& limits) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        fail(ErrorCode::IoError, path.string(), ": cannot open the file for reading: check the path");
    }
    const std::string name = path.string();
    CsvFile file;
    std::size_t dialect_line = 0;                      // the line that decided the separator
    std::size_t decimal_line = 0, decimal_column = 0;  // the number that decided the decimal mark
    bool header_seen = false, kind_known = false;
    std::size_t header_line = 0;

    struct Field {
        std::string_view text;
        std::size_t column;
    };
    std::vector<Field> fields;
    std::string normalized;

    // A number in the file's dialect, or nullopt for text. Throws for a number whose decimal mark
    // contradicts the file's or could be a thousands separator.
    auto number = [&](const Field& f, std::size_t line_no) -> std::optional<double> {
        if (file.separator == ',') return to_number(f.text);
        const std::size_t commas = static_cast<std::size_t>(std::count(f.text.begin(), f.text.end(), ','));
        const bool dot = f.text.find('.') != std::string_view::npos;
        normalized.assign(f.text);
        std::replace(normalized.begin(), normalized.end(), ',', '.');
        if (commas > 0 && dot) {
            std::string digits;
            for (char c : f.text) {
                if (c != '.') digits += c == ',' ? '.' : c;
            }
            if (commas == 1 && to_number(digits)) {
                fail(ErrorCode::ParseError, name, ":", line_no, ":", f.column, ": \"", printable_field(f.text),
                     "\" holds both '.' and ',': a thousands separator is not read; write the number without it (",
                     "e.g. 1234,5)");
            }
            return std::nullopt;
        }
        if (commas > 1) return std::nullopt;
        const auto v = to_number(normalized);
        if (!v) return std::nullopt;
        const char mark = commas == 1 ? ',' : dot ? '.' : '\0';
        if (mark != '\0') {
            if (decimal_line == 0) {
                file.decimal = mark;
                decimal_line = line_no;
                decimal_column = f.column;
            } else if (mark != file.decimal) {
                fail(ErrorCode::ParseError, name, ":", line_no, ":", f.column, ": \"", printable_field(f.text),
                     "\" has a decimal ", mark == ',' ? "comma" : "point", " but the number at ", decimal_line, ":",
                     decimal_column, " has a decimal ", file.decimal == ',' ? "comma" : "point",
                     mark == '.' ? " (in a decimal-comma file a '.' may be a thousands separator)" : "",
                     ": use one decimal mark in the whole file");
            }
        }
        return v;
    };

    auto split = [&](std::string_view s, std::size_t line_no) {
        fields.clear();
        if (file.separator == ';') {
            if (s.find(';') == std::string_view::npos) {
                fail(ErrorCode::ParseError, name, ":", line_no, ":1: no ';' on this line, but the file separates ",
                     "its fields with ';' (line ", dialect_line, "): use one separator in the whole file (",
                     columns_help, ")");
            }
            std::size_t start = 0;
            while (true) {
                const std::size_t end = std::min(s.find(';', start), s.size());
                std::size_t a = start, b = end;
                while (a < b && (s[a] == ' ' || s[a] == '\t')) ++a;
                while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t')) --b;
                if (a == b) {
                    fail(ErrorCode::ParseError, name, ":", line_no, ":", start + 1, ": expected a value, found ",
                         end >= s.size() ? "the end of the line" : "';'", ": give a value in every column (",
                         columns_help, ")");
                }
                fields.push_back({s.substr(a, b - a), a + 1});
                if (end >= s.size()) break;
                start = end + 1;
            }
            return;
        }
        if (const std::size_t semi = s.find(';'); semi != std::string_view::npos) {
            fail(ErrorCode::ParseError, name, ":", line_no, ":", semi + 1, ": ';' on this line, but the file ",
                 "separates its fields with ',' or blanks (line ", dialect_line,
                 "): use one separator in the whole file (';' with decimal commas, or ',' with decimal points)");
        }
        bool blank_separated = false;          // two fields with only blanks or tabs between them
        std::size_t comma_between_digits = 0;  // column of a ',' right between two digits
        std::size_t i = 0;
        while (i < s.size()) {
            while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
            if (i >= s.size()) break;
            std::size_t j = i;
            while (j < s.size() && s[j] != ',' && s[j] != ' ' && s[j] != '\t') ++j;
            if (j > i) fields.push_back({s.substr(i, j - i), i + 1});
            i = j;
            while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
            if (i < s.size() && s[i] == ',') {
                const std::size_t sep = i;
                if (sep > 0 && sep + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[sep - 1])) &&
                    std::isdigit(static_cast<unsigned char>(s[sep + 1])) && comma_between_digits == 0) {
                    comma_between_digits = sep + 1;
                }
                ++i;
                std::size_t k = i;
                while (k < s.size() && (s[k] == ' ' || s[k] == '\t')) ++k;
                if (k >= s.size() || s[k] == ',') {
                    fail(ErrorCode::ParseError, name, ":", line_no, ":", sep + 2,
                         ": expected a number after the separator, found ",
                         k >= s.size() ? "the end of the line" : "another separator",
                         ": give a value in every column (", columns_help, ")");
                }
            } else if (i < s.size() && i > j) {
                blank_separated = true;
            }
        }
        if (blank_separated && comma_between_digits != 0) {
            fail(ErrorCode::ParseError, name, ":", line_no, ":", comma_between_digits,
                 ": a ',' between two digits on a line whose fields are separated by blanks or tabs: this looks like ",
                 "decimal commas (\"800,5 -250,3\"), which cellframe reads only in a ';'-separated file: separate the ",
                 "fields with ';', or write decimal points");
        }
    };

    auto parse_header = [&](std::string_view text, std::size_t line_no) {
        std::size_t first = 0;
        bool label_column = false;
        if (!fields.empty()) {
            const std::string n0 = lowered_trimmed(fields[0].text);
            label_column = n0 == "name" || n0 == "label";
            first = label_column ? 1 : 0;
        }
        std::vector<std::string> names;
        for (std::size_t f = first; f < fields.size(); ++f) names.push_back(lowered_trimmed(fields[f].text));
        const CsvColumns* found = nullptr;
        for (const auto& h : csv_headers()) {
            if (h.names.size() == names.size() && std::equal(names.begin(), names.end(), h.names.begin())) {
                found = &h;
                break;
            }
        }
        std::string accepted;
        for (std::size_t k = 0; k < layouts.size(); ++k) {
            if (k > 0) accepted += k + 1 == layouts.size() ? " or " : ", ";
            accepted += "\"" + csv_header_text(layouts[k].kind) + "\"";
        }
        if (found == nullptr) {
            std::size_t bad = first;
            const auto known = [](const std::string& n) {
                for (const auto& h : csv_headers()) {
                    if (std::find(h.names.begin(), h.names.end(), n) != h.names.end()) return true;
                }
                return false;
            };
            while (bad < fields.size() && known(names[bad - first])) ++bad;
            const std::size_t column = bad < fields.size() ? fields[bad].column : 1;
            fail(ErrorCode::ParseError, name, ":", line_no, ":", column, ": the header line (a first line without ",
                 "numbers) \"", printable_field(text), "\" names no layout ", what, " reads: use the header ", accepted,
                 " (case does not matter; \"name,\" only when rows start with a label), or comment it out with '#'");
        }
        bool allowed = false;
        for (const auto& l : layouts) allowed = allowed || l.kind == found->kind;
        if (!allowed) {
            fail(ErrorCode::WrongKind, name, ":", line_no, ":1: the header declares ", csv_kind_text(found->kind),
                 ", but ", what, " takes ", csv_layouts_text(layouts), " (header ", accepted,
                 "): give the file made for it");
        }
        file.kind = found->kind;
        file.header = true;
        kind_known = true;
        header_line = line_no;
    };

    std::size_t line_no = 0;
    auto process = [&](std::string& line) {
        ++line_no;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line_no == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 BOM
        const std::size_t first = line.find_first_not_of(" \t");
        if (first == std::string::npos || line[first] == '#') return;
        if (dialect_line == 0) {
            dialect_line = line_no;
            file.separator = line.find(';') != std::string::npos ? ';' : ',';
        }
        split(line, line_no);
        CsvRow row;
        row.line = line_no;
        bool any_number = false;
        std::vector<std::optional<double>> values(fields.size());
        for (std::size_t f = 0; f < fields.size(); ++f) {
            values[f] = number(fields[f], line_no);
            any_number = any_number || values[f].has_value();
        }
        if (!any_number) {
            if (!header_seen && file.rows.empty()) {
                header_seen = true;
                parse_header(std::string_view(line).substr(first), line_no);
                return;
            }
            fail(ErrorCode::ParseError, name, ":", line_no, ":1: expected numbers (", columns_help, "), found none");
        }
        for (std::size_t f = 0; f < fields.size(); ++f) {
            if (values[f]) {
                row.values.push_back(*values[f]);
            } else if (f == 0) {
                row.label = std::string(fields[f].text);
            } else {
                fail(ErrorCode::ParseError, name, ":", line_no, ":", fields[f].column, ": expected a number, found \"",
                     printable_field(fields[f].text), "\" (", columns_help, "; decimal ",
                     file.separator == ';' ? "point '.' or comma ','" : "point '.'", ")");
            }
        }
        if (file.rows.size() >= limits.max_rows) {
            fail(ErrorCode::OutOfRange, name, ":", line_no, ": more than ", limits.max_rows,
                 " data rows, the limit of a CSV file: split the file or thin out its rows");
        }
        if (!kind_known) {
            const CsvLayout* match = nullptr;
            for (const auto& l : layouts) {
                if (csv_kind_columns(l.kind) == row.values.size() && (match == nullptr || l.without_header)) match = &l;
            }
            if (match == nullptr) {
                std::string expected;
                for (std::size_t k = 0; k < layouts.size(); ++k) {
                    if (k > 0) expected += k + 1 == layouts.size() ? " or " : ", ";
                    expected += std::to_string(csv_kind_columns(layouts[k].kind));
                }
                fail(ErrorCode::ParseError, name, ":", line_no, ":1: expected ", expected, " numbers (", columns_help,
                     "), found ", row.values.size());
            }
            if (!match->without_header) {
                fail(ErrorCode::WrongKind, name, ":", line_no, ":1: ", row.values.size(),
                     " numbers per row and no header line: a tool-touch file of ", csv_kind_text(CsvKind::Pose),
                     " looks like that as much as a file of ", csv_kind_text(match->kind), ", so ", what,
                     " does not guess: if the rows are ",
                     match->kind == CsvKind::PointPair ? "point pairs" : "of that kind", ", put the header line \"",
                     csv_header_text(match->kind), "\" first (without \"name,\" when the rows have no label)");
            }
            file.kind = match->kind;
            kind_known = true;
        }
        const std::size_t want = csv_kind_columns(file.kind);
        if (row.values.size() != want) {
            if (file.header) {
                fail(ErrorCode::ParseError, name, ":", line_no, ":1: expected ", want, " numbers (the header at line ",
                     header_line, " declares ", csv_kind_text(file.kind), "), found ", row.values.size());
            }
            fail(ErrorCode::ParseError, name, ":", line_no, ":1: expected ", want,
                 " numbers as in the first data row (line ", file.rows.front().line, "), found ", row.values.size(),
                 ": use one layout for the whole file (", columns_help, ")");
        }
        file.rows.push_back(std::move(row));
    };

    // Read in blocks so that neither a line nor the file grows beyond its limit (a device such as
    // /dev/zero has no end and no newline).
    std::string line;
    std::vector<char> block(std::size_t{1} << 16);
    std::size_t total = 0;
    while (true) {
        in.read(block.data(), static_cast<std::streamsize>(block.size()));
        const auto got = static_cast<std::size_t>(in.gcount());
        if (got == 0) break;
        total += got;
        if (total > limits.max_file_bytes) {
            fail(ErrorCode::OutOfRange, name, ": more than ", limits.max_file_bytes >> 20,
                 " MiB, the limit of a CSV file: is this the right file? (split a larger one)");
        }
        std::size_t start = 0;
        while (start < got) {
            const char* nl = static_cast<const char*>(std::memchr(block.data() + start, '\n', got - start));
            const std::size_t end = nl != nullptr ? static_cast<std::size_t>(nl - block.data()) : got;
            if (line.size() + (end - start) > limits.max_line_bytes) {
                fail(ErrorCode::OutOfRange, name, ":", line_no + 1, ": line longer than ", limits.max_line_bytes,
                     " bytes, the limit of a CSV line (a row of 7 numbers takes about 150): is this a CSV file?");
            }
            line.append(block.data() + start, end - start);
            if (nl == nullptr) break;
            process(line);
            line.clear();
            start = end + 1;
        }
    }
    if (in.bad()) fail(ErrorCode::IoError, name, ": reading the file failed");
    if (!line.empty()) process(line);
    if (file.rows.empty()) {
        fail(ErrorCode::ParseError, name, ": the file holds no data rows (", columns_help, ")");
    }
    return file;
}

std::string row_name(const CsvRow& row, std::size_t index) {
    if (!row.label.empty()) return row.label;
    return message("row ", index + 1, " (line ", row.line, ")");
}

std::vector<std::string> row_names(const std::vector<CsvRow>& rows) {
    std::vector<std::string> names;
    names.reserve(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) names.push_back(row_name(rows[i], i));
    return names;
}

// ---- formatting --------------------------------------------------------------------------------

char* write_number(char* first, double v, int width, int decimals) noexcept {
    // formatted at `first`, then moved right behind its padding
    char* const end = format_number_to(first, v, decimals);
    const auto n = end - first;
    if (n >= width) return end;
    const auto padding = static_cast<std::size_t>(width - n);
    std::memmove(first + padding, first, static_cast<std::size_t>(n));
    std::memset(first, ' ', padding);
    return end + padding;
}

std::string num_w(double v, int width, int decimals) {
    std::string s(number_max_chars(width), ' ');
    s.resize(static_cast<std::size_t>(write_number(s.data(), v, width, decimals) - s.data()));
    return s;
}

char* write_xyzwpr_text(char* first, const Xyzwpr& v, int decimals) noexcept {
    // this runs for every point of a listing: each value padded in place (num_w's characters)
    const auto value = [&](std::string_view name, double x, int width) {
        std::memcpy(first, name.data(), name.size());
        first = write_number(first + name.size(), x, width, decimals);
    };
    value("X ", v.x, decimals + 6);
    value("  Y ", v.y, decimals + 6);
    value("  Z ", v.z, decimals + 6);
    value("  W ", v.w, decimals + 5);
    value("  P ", v.p, decimals + 5);
    value("  R ", v.r, decimals + 5);
    return first;
}

std::string xyzwpr_text(const Xyzwpr& v, int decimals) {
    std::string s(xyzwpr_text_max_chars(decimals), ' ');
    s.resize(static_cast<std::size_t>(write_xyzwpr_text(s.data(), v, decimals) - s.data()));
    return s;
}

std::string point_text(const Eigen::Vector3d& p) {
    return "X " + num_w(p.x(), 9) + "  Y " + num_w(p.y(), 9) + "  Z " + num_w(p.z(), 9);
}

std::string pad(std::string s, std::size_t width) {
    if (s.size() < width) s.append(width - s.size(), ' ');
    return s;
}

// ---- output files ------------------------------------------------------------------------------

void add_output_options(CLI::App& sub, OutputOptions& opts) {
    sub.add_option("-o,--output", opts.out,
                   "Write the edited program to OUT (atomically: a temporary file, then rename)")
        ->type_name("OUT");
    sub.add_flag("--in-place", opts.in_place,
                 "Replace the input file itself (atomically); never done without this flag");
    sub.add_flag("--dry-run", opts.dry_run, "Report what would change, write nothing");
    sub.add_flag("--force", opts.force,
                 "Replace OUT when it already exists, and a read-only OUT or input (it keeps its mode and owner; "
                 "the input file still needs --in-place). Never a device, FIFO, dangling link or directory");
}

namespace {

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
    std::error_code ec;
    if (std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec)) {
        const bool eq = std::filesystem::equivalent(a, b, ec);
        if (!ec) return eq;
    }
    return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

/// What write_ls refuses whatever the options, and a read-only file without --force, said before
/// the input is read. `what` names the file ("'-o OUT'", "--in-place: the input FILE").
void check_target(const fanuc::OutputTarget& t, const std::string& name, const std::string& via,
                  const OutputOptions& opts) {
    const std::string what = name + via;
    using Kind = fanuc::OutputTarget::Kind;
    switch (t.kind) {
        case Kind::Other:
            throw UsageError(message(what, " is ", t.kind_name,
                                     ", not a regular file: only a regular file or a new name is written, --force or "
                                     "not; give the name of a file"));
        case Kind::DanglingLink:
            throw UsageError(message(name, " is a symbolic link to ", t.path.string(),
                                     ", which does not exist: writing through it would create a file wherever it "
                                     "points, and replacing it would turn the link into a file, --force or not; "
                                     "remove the link, or give the name of the file to write"));
        case Kind::Regular:
            if (t.hard_links > 1) {
                throw UsageError(message(what, " has ", t.hard_links,
                                         " hard links (names of the same file): replacing it would give only this name "
                                         "the new program, the other names (",
                                         t.hard_links - 1,
                                         ") keeping the old one; write to another name (-o), or "
                                         "remove the other links first (find / -xdev -samefile ",
                                         t.path.string(), " lists them)"));
            }
            if (t.read_only && !opts.force) {
                throw UsageError(message(what,
                                         " is read-only: pass --force to replace it (it stays read-only, with "
                                         "its owner), or choose another name"));
            }
            break;
        case Kind::New:
        case Kind::Directory: break;
    }
}

}  // namespace

std::filesystem::path resolve_output(const std::filesystem::path& input, const OutputOptions& opts) {
    const int chosen = (opts.out.empty() ? 0 : 1) + (opts.in_place ? 1 : 0) + (opts.dry_run ? 1 : 0);
    if (chosen == 0) {
        throw UsageError(
            "no output given: write the result with -o OUT, or replace the input with --in-place, or "
            "only report with --dry-run");
    }
    if (chosen > 1) throw UsageError("give only one of -o OUT, --in-place and --dry-run");
    if (opts.dry_run) return {};
    if (opts.in_place) {
        const fanuc::OutputTarget t = fanuc::inspect_output(input);
        const std::string via = t.link.empty() ? std::string() : message(" (a symbolic link to ", t.path.string(), ")");
        check_target(t, message("--in-place: the input ", input.string()), via, opts);
        return input;
    }
    const std::filesystem::path out(opts.out);
    if (same_file(out, input)) {
        throw UsageError(message("refusing to overwrite the input file ", input.string(), " (-o ", opts.out,
                                 " is the same file): write to another file, or pass --in-place instead of -o "
                                 "to replace the input"));
    }
    std::error_code ec;
    const bool ends_in_separator = !opts.out.empty() && (opts.out.back() == '/' || opts.out.back() == '\\');
    if (std::filesystem::is_directory(out, ec) || ends_in_separator) {
        // a directory is never replaced, --force or not: say what to give instead
        const std::string dir = ends_in_separator ? opts.out.substr(0, opts.out.size() - 1) : opts.out;
        const std::string example = (std::filesystem::path(dir) / input.filename()).generic_string();
        throw UsageError(message(
            "'-o ", opts.out, "': ",
            std::filesystem::is_directory(out, ec) ? "it is a directory" : "it names a directory (it ends with '/')",
            "; give a file name such as ", example));
    }
    const fanuc::OutputTarget t = fanuc::inspect_output(out);
    const std::string via = t.link.empty() ? std::string() : message(" (a symbolic link to ", t.path.string(), ")");
    check_target(t, message("'-o ", opts.out, "'"), via, opts);
    if (t.kind == fanuc::OutputTarget::Kind::Regular && !opts.force) {
        throw UsageError(message("the output file ", opts.out, via,
                                 " already exists: pass --force to replace it, or choose another name"));
    }
    return out;
}

fanuc::WriteResult write_program(const fanuc::Program& program, const std::filesystem::path& out,
                                 const OutputOptions& opts) {
    fanuc::WriteOptions w;
    w.allow_overwrite_input = opts.in_place;
    w.allow_overwrite_existing = opts.in_place || opts.force;
    w.allow_replace_read_only = opts.force;
    try {
        return fanuc::write_ls(program, out, w);
    } catch (const Error& e) {
        // resolve_output checked before the input was read; what changed since is said in the
        // CLI's words (the library's messages name WriteOptions)
        if (e.code() != ErrorCode::InvalidArgument) throw;
        const fanuc::OutputTarget t = fanuc::inspect_output(out);
        if (!w.allow_overwrite_existing && t.kind != fanuc::OutputTarget::Kind::New) {
            throw UsageError(message("the output file ", out.string(),
                                     " already exists: another program created it while this one was writing, and "
                                     "it was not replaced; pass --force to replace it, or choose another name"));
        }
        if (t.kind == fanuc::OutputTarget::Kind::Regular && t.read_only && !opts.force) {
            throw UsageError(
                message(t.path.string(), " is read-only: pass --force to replace it (it stays read-only)"));
        }
        throw;
    }
}

}  // namespace cellframe::cli
