// .LS writing (include/cellframe/fanuc/ls.hpp): to_ls_text (unchanged groups from their original
// bytes, changed ones regenerated in the controller's layout), write_ls (atomic: checks of the
// target, temporary file with the target's mode and owner, fsync, rename or link without replace,
// fsync of the directory; docs/cli.md "Write protocol") and the /POS number format.

#include <algorithm>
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

void append_number(std::string& out, double v) {
    if (!std::isfinite(v)) {
        detail::fail(ErrorCode::NonFinite, "a /POS value is ", v, ": every value written must be a finite number");
    }
    // /POS values are mm (X, Y, Z, linear axes) or degrees (W, P, R, rotary axes), both limited to
    // ±1e6: a controller never holds more, and the text stays short (at most "-1000000.000")
    static_assert(tol::max_length_mm == 1e6 && tol::max_angle_deg == 1e6, "update the message");
    if (!(std::abs(v) <= tol::max_length_mm)) {
        detail::fail(ErrorCode::OutOfRange, "a /POS value is ", v,
                     ", beyond the plausibility limit of ±1e+06 mm or deg (tol::max_length_mm, tol::max_angle_deg): "
                     "no controller holds such a value; check the edit that produced it");
    }
    if (std::abs(v) < tol::print_zero) {
        out += "0.000";
        return;
    }
    char buf[32];
    auto [p, ec] = detail::to_chars_fixed(buf, buf + sizeof buf, v, 3);  // std::to_chars's characters, faster
    std::string_view s(buf, static_cast<std::size_t>(p - buf));
    if (s == "0.000" || s == "-0.000") {
        out += "0.000";
        return;
    }
    if (s.size() >= 2 && s[0] == '0' && s[1] == '.') {
        s.remove_prefix(1);
    } else if (s.size() >= 3 && s[0] == '-' && s[1] == '0' && s[2] == '.') {
        out += '-';
        s.remove_prefix(2);
    }
    out += s;
}

void append_field(std::string& out, double v, std::size_t width = 10) {
    std::string num;
    append_number(num, v);
    if (num.size() < width) out.append(width - num.size(), ' ');
    out += num;
}

bool prints_same_value(double a, double b) {
    if (a == b) return true;
    std::string sa;
    std::string sb;
    append_number(sa, a);
    append_number(sb, b);
    return sa == sb;
}

bool prints_same_axes(const std::vector<AxisValue>& a, const std::vector<AxisValue>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].unit != b[i].unit || a[i].untaught != b[i].untaught) return false;
        if (!a[i].untaught && !prints_same_value(a[i].value, b[i].value)) return false;
    }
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
    const auto k = raw.find_first_of("\r\n");
    if (k == std::string_view::npos) return {};
    if (raw[k] == '\r' && k + 1 < raw.size() && raw[k + 1] == '\n') return raw.substr(k, 2);
    return raw.substr(k, 1);
}

void ensure_line_start(std::string& out, std::string_view eol) {
    if (!out.empty() && out.back() != '\n' && out.back() != '\r') out += eol;
}

void append_stars(std::string& out) { out += " ********"; }

void append_axis(std::string& out, std::string_view name, const AxisValue& v, bool untaught) {
    out += '\t';
    out += name;
    out += '=';
    if (untaught) {
        append_stars(out);
    } else {
        append_field(out, v.value);
    }
    out += v.unit == AxisUnit::Mm ? "  mm" : " deg";
}

void append_frame_number(std::string& out, const std::optional<int>& n) {
    if (n) {
        out += std::to_string(*n);
    } else {
        out += 'F';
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
    out += "   GP";
    out += std::to_string(g.group);
    out += ':';
    out += eol;
    out += "\tUF : ";
    append_frame_number(out, g.uframe);
    out += ", UT : ";
    append_frame_number(out, g.utool);
    out += ",\t";
    const bool cartesian = g.representation == Representation::Cartesian;
    const bool all_stars = all_values_untaught(g);
    if (g.has_config) {
        const bool same_config = g.original.has_config && g.config == g.original.config && !g.config_text.empty();
        out += "\t";
        out += g.config_keyword.empty() ? std::string_view("CONFIG") : std::string_view(g.config_keyword);
        out += " : '";
        out += (same_config || !g.config_parsed) ? g.config_text : g.config.to_string();
        out += "',";
    }
    out += eol;
    // a group whose every value is "********" is written as controllers write it: no ',' after
    // "R = ******** deg" and "E1 = ********  mm" on the next line
    bool every_value_starred = all_stars;
    if (!all_stars && cartesian) {
        every_value_starred = !g.taught;
        for (bool u : g.untaught_xyzwpr) every_value_starred = every_value_starred && u;
        for (const auto& e : g.extended_axes) every_value_starred = every_value_starred && e.untaught;
    }
    if (cartesian) {
        static constexpr std::string_view names[6] = {"X", "Y", "Z", "W", "P", "R"};
        const double v[6] = {g.xyzwpr.x, g.xyzwpr.y, g.xyzwpr.z, g.xyzwpr.w, g.xyzwpr.p, g.xyzwpr.r};
        for (std::size_t k = 0; k < 6; ++k) {
            out += '\t';
            out += g.name_prefix;
            out += names[k];
            out += std::string_view(" = ");
            if (all_stars || g.untaught_xyzwpr[k]) {
                out += std::string_view("********");  // "X = ********  mm"
            } else {
                append_field(out, v[k], 9);  // "X =   550.000": a blank, then 9 wide (widening beyond)
            }
            out += k < 3 ? std::string_view("  mm") : std::string_view(" deg");
            if (k == 2) {
                out += ',';
                out += eol;
            } else if (k < 5) {
                out += ',';
            }
        }
        if (!g.extended_axes.empty() && !every_value_starred) out += ',';
        out += eol;
    } else {
        if (g.joints.empty() || g.joints.size() > max_joints) {
            detail::fail(ErrorCode::InvalidArgument, "the joint group GP", g.group, " has ", g.joints.size(),
                         " joints: 1 to ", max_joints, " (J1..J9) can be written");
        }
        for (std::size_t k = 0; k < g.joints.size(); ++k) {
            append_axis(out, "J" + std::to_string(k + 1), g.joints[k], all_stars || g.joints[k].untaught);
            const bool last = k + 1 == g.joints.size();
            if (!last || !g.extended_axes.empty()) out += ',';
            if (last || k % 3 == 2) out += eol;
        }
    }
    for (std::size_t k = 0; k < g.extended_axes.size(); ++k) {
        if (cartesian && every_value_starred) {
            out += "\tE";  // "E1 = ********  mm"
            out += std::to_string(k + 1);
            out += " = ********";
            out += g.extended_axes[k].unit == AxisUnit::Mm ? "  mm" : " deg";
        } else {
            append_axis(out, "E" + std::to_string(k + 1), g.extended_axes[k], all_stars || g.extended_axes[k].untaught);
        }
        if (k + 1 < g.extended_axes.size()) {
            out += ',';
        } else {
            out += eol;
        }
    }
}

void write_position(std::string& out, const Position& p, std::string_view default_eol) {
    std::string_view eol = first_eol(p.header_raw);
    if (eol.empty()) eol = default_eol;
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
        ensure_line_start(out, eol);
        out += "P[";
        out += std::to_string(p.number);
        if (p.comment) {
            out += ":\"";
            out += *p.comment;
            out += '"';
        }
        out += "]{";
        out += eol;
    }
    for (const auto& g : p.groups) {
        const bool keep = !g.raw.empty() &&
                          (static_cast<const GroupValues&>(g) == g.original || ls_internal::prints_same(g, g.original));
        if (keep) {
            out += g.raw;
        } else {
            std::string_view geol = first_eol(g.raw);
            if (geol.empty()) geol = eol;
            ensure_line_start(out, geol);
            write_group(out, g, geol);
        }
    }
    if (p.footer_raw.empty()) {
        ensure_line_start(out, eol);
        out += "};";
        out += eol;
    } else {
        out += p.footer_raw;
    }
}

template <typename Lines>
void append_lines(std::string& out, const Lines& lines) {
    for (const auto& l : lines) {
        out += l.text;
        out += l.eol;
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
        const double va[6] = {a.xyzwpr.x, a.xyzwpr.y, a.xyzwpr.z, a.xyzwpr.w, a.xyzwpr.p, a.xyzwpr.r};
        const double vb[6] = {b.xyzwpr.x, b.xyzwpr.y, b.xyzwpr.z, b.xyzwpr.w, b.xyzwpr.p, b.xyzwpr.r};
        for (std::size_t k = 0; k < 6; ++k) {
            if (!a.untaught_xyzwpr[k] && !prints_same_value(va[k], vb[k])) return false;
        }
    } else if (!prints_same_axes(a.joints, b.joints)) {
        return false;
    }
    return prints_same_axes(a.extended_axes, b.extended_axes);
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
