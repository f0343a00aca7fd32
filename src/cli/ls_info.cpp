// `cellframe ls info`: what a FANUC .LS program holds, as text or JSON; reads only (docs/cli.md).

#include <cellframe/core/format.hpp>
#include <cellframe/fanuc/ls.hpp>
#include <cellframe/fanuc/ls_edit.hpp>

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common.hpp"
#include "csv_out.hpp"
#include "json.hpp"
#include "ls_common.hpp"
#include "progress.hpp"

namespace cellframe::cli {

namespace {

using fanuc::Program;

struct InfoOptions {
    std::string file;
    std::string points;
    bool json = false;
    bool brief = false;
    bool csv = false;  ///< --csv: the points as a table
};

/// csv_number(v) written to `out` (no string per value).
void append_csv_number(StdoutBuffer& out, double v) {
    out.put(40, [v](char* p) { return std::to_chars(p, p + 40, v).ptr; });  // csv_number's characters
}

/// `ls info --csv`: one row per group of every listed position, the values as read (docs/cli.md,
/// "ls info"): point,comment,group,representation,taught,uf,ut,config,x,y,z,w,p,r,j1..j9,e1..e3;
/// the cells a group does not have are empty (joints of a Cartesian group, an untaught value).
void print_points_csv(const Program& prog, const std::function<bool(int)>& listed) {
    StdoutBuffer out;
    out << "point,comment,group,representation,taught,uf,ut,config,x,y,z,w,p,r,j1,j2,j3,j4,j5,j6,j7,j8,j9,e1,e2,e3\n";
    auto axes = [&](const std::vector<fanuc::AxisValue>& v, std::size_t n) {
        for (std::size_t i = 0; i < n; ++i) {
            out << ",";
            if (i < v.size() && !v[i].untaught) append_csv_number(out, v[i].value);
        }
    };
    for (const auto& p : prog.positions) {
        if (!listed(p.number)) continue;
        for (const auto& g : p.groups) {
            const bool cart = g.representation == fanuc::Representation::Cartesian;
            out << p.number << "," << (p.comment ? csv_text(*p.comment) : std::string()) << "," << g.group << ","
                << (cart ? "cartesian" : "joint") << "," << (g.taught ? "yes" : "no") << ","
                << (g.uframe ? std::to_string(*g.uframe) : "F") << "," << (g.utool ? std::to_string(*g.utool) : "F")
                << "," << (cart && g.has_config ? csv_text(g.config_text) : std::string());
            const double v[6] = {g.xyzwpr.x, g.xyzwpr.y, g.xyzwpr.z, g.xyzwpr.w, g.xyzwpr.p, g.xyzwpr.r};
            for (std::size_t i = 0; i < 6; ++i) {
                out << ",";
                if (cart && !g.untaught_xyzwpr[i]) append_csv_number(out, v[i]);
            }
            axes(cart ? std::vector<fanuc::AxisValue>{} : g.joints, 9);
            axes(g.extended_axes, 3);
            out << "\n";
        }
    }
}

std::string frame_text(const fanuc::ActiveFrame& f) {
    switch (f.state) {
        case fanuc::ActiveFrame::State::NotSet: return "-";
        case fanuc::ActiveFrame::State::Number: return std::to_string(f.number);
        case fanuc::ActiveFrame::State::Unknown: return "?";
    }
    return "?";
}

/// Groups the program uses: those in /POS, else DEFAULT_GROUP, else GP1.
std::vector<int> program_groups(const Program& prog) {
    std::set<int> gs;
    int last = 0;  // GP numbers are 1 or more: skips the set for a run of points in one group
    for (const auto& p : prog.positions) {
        for (const auto& g : p.groups) {
            if (g.group != last) gs.insert(g.group);
            last = g.group;
        }
    }
    if (gs.empty()) {
        if (const auto dg = fanuc::default_group(prog)) {
            for (int i = 0; i < fanuc::max_motion_groups; ++i) {
                if ((*dg)[static_cast<std::size_t>(i)]) gs.insert(i + 1);
            }
        }
    }
    if (gs.empty()) gs.insert(1);
    return {gs.begin(), gs.end()};
}

/// A group of the program: the library's summary of its points (empty for a group no point has),
/// and the UF / UT numbers written in its points, taught or not.
struct GroupInfo {
    fanuc::GroupSummary summary;
    std::vector<int> uframes, utools;
};

std::vector<GroupInfo> group_infos(const Program& prog, const fanuc::ProgramSummary& summary,
                                   const std::vector<int>& group_numbers) {
    // the UF / UT numbers of every group in one pass over /POS (a set insert only when the number
    // differs from the group's previous one: programs hold long runs of points in one frame)
    struct Numbers {
        std::set<int> ufs, uts;
        std::optional<int> last_uf, last_ut;
    };
    std::map<int, Numbers> numbers;
    for (const auto& p : prog.positions) {
        for (const auto& pg : p.groups) {
            Numbers& n = numbers[pg.group];
            if (pg.uframe && pg.uframe != n.last_uf) n.ufs.insert(*pg.uframe);
            if (pg.utool && pg.utool != n.last_ut) n.uts.insert(*pg.utool);
            if (pg.uframe) n.last_uf = pg.uframe;
            if (pg.utool) n.last_ut = pg.utool;
        }
    }
    std::vector<GroupInfo> out;
    for (int g : group_numbers) {
        GroupInfo info;
        info.summary.group = g;
        for (const auto& gs : summary.groups) {
            if (gs.group == g) info.summary = gs;
        }
        if (const auto it = numbers.find(g); it != numbers.end()) {
            info.uframes.assign(it->second.ufs.begin(), it->second.ufs.end());
            info.utools.assign(it->second.uts.begin(), it->second.uts.end());
        }
        out.push_back(std::move(info));
    }
    return out;
}

struct TextStats {
    std::size_t crlf = 0, lf = 0, cr = 0;
    bool ascii = true, valid_utf8 = true;
};

TextStats text_stats(const std::string& t) {
    // whole-text passes the compiler vectorises, then the CRs one by one (none in an LF file)
    TextStats s;
    const auto total_lf = static_cast<std::size_t>(std::count(t.begin(), t.end(), '\n'));
    unsigned char high = 0;
    for (const char c : t) high |= static_cast<unsigned char>(c);
    s.ascii = (high & 0x80U) == 0;
    for (std::size_t i = t.find('\r'); i != std::string::npos; i = t.find('\r', i + 1)) {
        if (i + 1 < t.size() && t[i + 1] == '\n') {
            ++s.crlf;
        } else {
            ++s.cr;
        }
    }
    s.lf = total_lf - s.crlf;
    if (!s.ascii) s.valid_utf8 = utf8(t) == t;
    return s;
}

/// The '\n' in `t`, a memchr from each to the next (std::count took 3 instructions a byte).
std::size_t count_lf(std::string_view t) {
    std::size_t n = 0;
    const char* const end = t.data() + t.size();
    for (const char* p = t.data(); p != end; ++p, ++n) {
        p = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
        if (p == nullptr) break;
    }
    return n;
}

/// The bytes of `t` or-ed together (0x80 set when one is not ASCII), eight at a time.
unsigned char high_bits(std::string_view t) {
    std::uint64_t words = 0;
    std::size_t i = 0;
    for (; i + 8 <= t.size(); i += 8) {
        std::uint64_t w = 0;
        std::memcpy(&w, t.data() + i, 8);
        words |= w;
    }
    for (; i < t.size(); ++i) words |= static_cast<unsigned char>(t[i]);
    return (words & 0x8080808080808080ULL) != 0 ? 0x80 : 0;
}

/// text_stats(fanuc::to_ls_text(prog)) without building the text: `file`'s bytes in blocks (a
/// program as read writes back byte-identical, the reader's first promise), a CR at a block's end
/// counted with the next block. The whole text for what is not a regular file (a pipe is read once)
/// or not ASCII (the UTF-8 check needs it all). The 22 MB copy was 6 % of `ls info` at 100,000 points.
TextStats program_text_stats(const Program& prog, const std::string& file) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(file, ec) && !ec) {
        std::ifstream in(file, std::ios::binary);
        TextStats s;
        std::size_t total_lf = 0;
        bool pending_cr = false;  // the previous block ended in '\r'
        unsigned char high = 0;
        std::vector<char> block(std::size_t{1} << 16);
        while (in) {
            in.read(block.data(), static_cast<std::streamsize>(block.size()));
            const std::string_view t(block.data(), static_cast<std::size_t>(in.gcount()));
            if (t.empty()) break;
            if (pending_cr) {
                ++(t.front() == '\n' ? s.crlf : s.cr);
                pending_cr = false;
            }
            total_lf += count_lf(t);
            high |= high_bits(t);
            for (std::size_t i = t.find('\r'); i != std::string_view::npos; i = t.find('\r', i + 1)) {
                if (i + 1 == t.size()) {
                    pending_cr = true;
                } else {
                    ++(t[i + 1] == '\n' ? s.crlf : s.cr);
                }
            }
        }
        if (pending_cr) ++s.cr;
        if (!in.bad() && (high & 0x80U) == 0) {
            s.lf = total_lf - s.crlf;
            return s;
        }
    }
    return text_stats(fanuc::to_ls_text(prog));
}

std::string line_end_text(const TextStats& s) {
    const int kinds = (s.crlf > 0) + (s.lf > 0) + (s.cr > 0);
    if (kinds == 0) return "none (one line)";
    if (kinds == 1) return s.crlf > 0 ? "CRLF" : s.lf > 0 ? "LF" : "CR";
    return message("mixed (", s.crlf, " CRLF, ", s.lf, " LF, ", s.cr, " CR)");
}

std::string encoding_text(const TextStats& s) {
    if (s.ascii) return "ASCII";
    return s.valid_utf8 ? "UTF-8 (non-ASCII bytes)" : "8-bit, not UTF-8 (ISO-8859-1 as German controllers write)";
}

/// "X, Y, E1".
std::string join_strings(const std::vector<std::string>& v) {
    std::string out;
    for (const auto& x : v) out += (out.empty() ? "" : ", ") + x;
    return out;
}

/// The axes of an untaught group written "********", in file order: X..R (with the group's name
/// prefix, RX..RR), J1..Jn, E1..E3. A group untaught without a value flagged (UF/UT "F", every
/// value "********" as the writer writes it) lists every axis. Empty for a taught group.
std::vector<std::string> untaught_axes(const fanuc::PositionGroup& g) {
    std::vector<std::string> flagged, every;
    if (g.taught) return flagged;
    if (g.representation == fanuc::Representation::Cartesian) {
        static constexpr const char* names[] = {"X", "Y", "Z", "W", "P", "R"};
        for (std::size_t k = 0; k < 6; ++k) {
            every.push_back(g.name_prefix + names[k]);
            if (g.untaught_xyzwpr[k]) flagged.push_back(every.back());
        }
    } else {
        for (std::size_t k = 0; k < g.joints.size(); ++k) {
            every.push_back("J" + std::to_string(k + 1));
            if (g.joints[k].untaught) flagged.push_back(every.back());
        }
    }
    for (std::size_t k = 0; k < g.extended_axes.size(); ++k) {
        every.push_back("E" + std::to_string(k + 1));
        if (g.extended_axes[k].untaught) flagged.push_back(every.back());
    }
    return flagged.empty() ? every : flagged;
}

/// "X   500.000  Y ********  Z ..." (xyzwpr_text's layout and widths, "********" for each untaught value).
std::string xyzwpr_text_untaught(const fanuc::PositionGroup& g) {
    static constexpr const char* names[] = {"X ", "  Y ", "  Z ", "  W ", "  P ", "  R "};
    static constexpr int widths[] = {9, 9, 9, 8, 8, 8};
    std::string out;
    const double v[] = {g.xyzwpr.x, g.xyzwpr.y, g.xyzwpr.z, g.xyzwpr.w, g.xyzwpr.p, g.xyzwpr.r};
    for (std::size_t k = 0; k < 6; ++k) {
        out += names[k];
        const std::string n = g.untaught_xyzwpr[k] ? std::string("********") : format_number(v[k], 3);
        if (n.size() < static_cast<std::size_t>(widths[k]))
            out.append(static_cast<std::size_t>(widths[k]) - n.size(), ' ');
        out += n;
    }
    return out;
}

/// The whole program as the JSON document of `ls info --json`.
json info_json(const InfoOptions& o, const Program& prog, const fanuc::ProgramSummary& summary,
               const std::vector<GroupInfo>& groups, const std::vector<int>& group_numbers,
               const std::function<bool(int)>& listed) {
    const TextStats stats = program_text_stats(prog, o.file);
    const auto comment = fanuc::program_comment(prog);
    json j;
    j["file"] = o.file;
    j["program"] = utf8(prog.name);
    j["subtype"] = utf8(prog.subtype);
    j["comment"] = comment ? json(utf8(*comment)) : json(nullptr);
    j["line_ends"] = {{"crlf", stats.crlf}, {"lf", stats.lf}, {"cr", stats.cr}};
    j["encoding"] = stats.ascii ? "ascii" : stats.valid_utf8 ? "utf-8" : "8-bit";
    j["instructions"] = prog.instructions.size();
    j["motions"] = to_json(summary, prog);
    json jg = json::array();
    for (const GroupInfo& g : groups) jg.push_back(to_json(g.summary, g.uframes, g.utools));
    j["groups"] = std::move(jg);
    json jp = json::array();
    for (const auto& p : prog.positions) {
        if (!listed(p.number)) continue;
        json jpos = to_json(p);
        for (std::size_t k = 0; k < p.groups.size(); ++k) {
            if (!p.groups[k].taught) jpos["groups"][k]["untaught_axes"] = untaught_axes(p.groups[k]);
        }
        jp.push_back(std::move(jpos));
    }
    j["positions"] = std::move(jp);
    json jm = json::array();
    for (const auto& ins : prog.instructions) {
        if (ins.motion) jm.push_back(to_json(ins, prog, group_numbers));
    }
    j["motion_lines"] = std::move(jm);
    json jmm = json::array();
    for (const auto& m : summary.frame_mismatches) jmm.push_back(to_json(m, prog));
    j["frame_mismatches"] = std::move(jmm);
    j["incremental_points"] = fanuc::incremental_points(prog);
    j["unused_points"] = summary.unused_points;
    j["undefined_points"] = summary.undefined_points;
    return j;
}

void run_info(const InfoOptions& o) {
    std::vector<fanuc::NumberRange> filter;
    if (!o.points.empty()) filter = parse_points_option(o.points);
    const std::function<bool(int)> listed = [&](int n) {
        if (filter.empty()) return true;
        return std::any_of(filter.begin(), filter.end(), [n](const auto& r) { return n >= r.first && n <= r.last; });
    };

    Progress progress;
    progress.stage("reading " + o.file);
    const Program& prog = keep_until_exit(fanuc::read_ls(o.file));  // not freed: the process ends
    if (!filter.empty()) {
        // a list that matches no point is an error, as for the editing commands (not an empty list)
        SelectionOptions given;
        given.points = o.points;
        fanuc::PointSelection sel;
        sel.numbers = filter;
        check_selection(prog, given, sel, fanuc::FrameScope::Any);
    }
    progress.stage("summarising " + o.file);
    const fanuc::ProgramSummary summary = fanuc::summarize(prog);
    const std::vector<int> group_numbers = program_groups(prog);
    const std::vector<GroupInfo> groups = group_infos(prog, summary, group_numbers);
    if (o.csv) {
        progress.done();
        print_points_csv(prog, listed);
        return;
    }
    if (o.json) {
        const json document = info_json(o, prog, summary, groups, group_numbers, listed);
        progress.done();
        print_json(document);
        return;
    }
    progress.done();

    const TextStats stats = program_text_stats(prog, o.file);
    const auto comment = fanuc::program_comment(prog);
    const auto inc = fanuc::incremental_points(prog);
    // in one pass over /MN (each reads the whole instruction list): the instructions that set
    // UFRAME_NUM / UTOOL_NUM, and the program line numbers ("  12:") of file lines, for messages in
    // the pendant's terms (sorted by file line: instructions are in file order, each on its own lines)
    std::map<std::size_t, std::string> frame_settings;
    std::vector<std::pair<std::size_t, int>> number_at;
    for (const auto& ins : prog.instructions) {
        if (ins.number) number_at.emplace_back(ins.source_line, *ins.number);
        for (int g : group_numbers) {
            const auto gi = static_cast<std::size_t>(g - 1);
            for (const auto* f : {&ins.uframe[gi], &ins.utool[gi]}) {
                if (f->state == fanuc::ActiveFrame::State::NotSet) continue;
                // every instruction after a UFRAME_NUM= names it: insert once, copy only a change
                const std::string_view set_by = fanuc::set_by_text(prog, *f);
                const auto [it, inserted] = frame_settings.try_emplace(f->set_at_line, set_by);
                if (!inserted && it->second != set_by) it->second = set_by;
            }
        }
    }
    const auto by_line = [](const auto& a, const auto& b) { return a.first < b.first; };
    if (!std::is_sorted(number_at.begin(), number_at.end(), by_line)) {
        std::stable_sort(number_at.begin(), number_at.end(), by_line);
    }
    auto line_number = [&](std::size_t source_line) -> const int* {
        // the last entry of the line, as a map assigned in file order kept it
        const auto it = std::upper_bound(number_at.begin(), number_at.end(), source_line,
                                         [](std::size_t line, const auto& entry) { return line < entry.first; });
        return it == number_at.begin() || std::prev(it)->first != source_line ? nullptr : &std::prev(it)->second;
    };
    auto line_label = [&](std::size_t source_line) {
        const int* n = line_number(source_line);
        return n == nullptr ? "file line " + std::to_string(source_line) : num_w(static_cast<double>(*n), 4, 0);
    };
    auto trim_label = [](std::string s) { return s.erase(0, s.find_first_not_of(' ')); };
    auto frame_pairs = [](const fanuc::GroupSummary& gs) {
        std::string out;
        for (const auto& [uf, ut] : gs.frames) out += (out.empty() ? "" : ", ") + message("UF ", uf, " UT ", ut);
        return out.empty() ? std::string("-") : out;
    };

    StdoutBuffer out;
    out << "Program " << printable(prog.name);
    if (!prog.subtype.empty()) out << " (" << printable(prog.subtype) << ")";
    out << "   file " << printable(o.file) << "\n";
    if (comment && !comment->empty()) out << "  comment       \"" << printable(*comment) << "\"\n";
    out << "  line ends     " << line_end_text(stats) << "; bytes " << encoding_text(stats) << "\n";
    const auto types = count_motion_types(prog);
    out << "  /MN           " << prog.instructions.size() << " instructions, " << summary.motions << " motions (J "
        << types[0] << ", L " << types[1] << ", C " << types[2] << ", A " << types[3] << ")";
    const std::pair<std::size_t, const char*> extra[] = {
        {summary.register_motions, "to a PR"},           {summary.palletizing_motions, "to a palletizing point"},
        {summary.offset_motions, "with Offset"},         {summary.tool_offset_motions, "with Tool_Offset"},
        {summary.vision_offset_motions, "with VOFFSET"}, {summary.incremental_motions, "INC"}};
    for (const auto& [n, what] : extra) {
        if (n > 0) out << ", " << n << " " << what;
    }
    out << "\n";
    out << "  /POS          " << prog.positions.size() << " positions";
    if (!prog.positions.empty()) {
        std::vector<int> nums;
        for (const auto& p : prog.positions) nums.push_back(p.number);
        out << ", P[" << *std::min_element(nums.begin(), nums.end()) << "] to P["
            << *std::max_element(nums.begin(), nums.end()) << "]";
    }
    out << "\n";
    out << "Groups\n";
    for (const GroupInfo& g : groups) {
        const fanuc::GroupSummary& gs = g.summary;
        out << "  GP" << gs.group << "  " << gs.cartesian + gs.joint + gs.untaught << " points: " << gs.cartesian
            << " Cartesian, " << gs.joint << " joint, " << gs.untaught << " untaught;  taught in " << frame_pairs(gs)
            << "\n";
    }
    if (!frame_settings.empty()) {
        out << "Frame instructions in /MN (program line: instruction)\n";
        for (const auto& [line, text] : frame_settings)
            out << "  " << line_label(line) << ": " << printable(text) << "\n";
    }
    if (!o.brief) {
        out << "Motions (" << summary.motions
            << "; the UF/UT active at each: '-' not set in the program, '?' set at run time)\n";
        // each line written straight into the buffer (line_label's, pad's and xyzwpr_text's
        // characters): a string per number, name or target was most of the listing's cost
        for (const auto& ins : prog.instructions) {
            if (!ins.motion) continue;
            out << "  ";
            if (const int* n = line_number(ins.source_line)) {
                out.number(static_cast<double>(*n), 4, 0);
            } else {
                out << "file line " << ins.source_line;
            }
            out << ":" << static_cast<char>(ins.motion->type) << " ";
            const std::size_t targets_start = out.written();
            for (const auto& t : ins.motion->targets) {
                if (out.written() != targets_start) out << "  ";
                append_printable(out, t.position.text);
                for (const auto& off : t.offsets) append_offset_text(out << " ", off);
            }
            if (ins.motion->incremental) out << " INC";
            if (const std::size_t n = out.written() - targets_start; n < 40) out.spaces(40 - n);
            std::string frames;
            for (int g : group_numbers) {
                const auto gi = static_cast<std::size_t>(g - 1);
                if (!frames.empty()) frames += ", ";
                if (group_numbers.size() > 1) frames += "GP" + std::to_string(g) + " ";
                frames += "UF " + frame_text(ins.uframe[gi]) + " UT " + frame_text(ins.utool[gi]);
            }
            out << "  " << frames << "\n";
        }
        out << "Points\n";
        const auto frame_number = [&](const std::optional<int>& n) {
            if (n) {
                out << *n;
            } else {
                out << "F";
            }
        };
        const auto value = [&](const fanuc::AxisValue& a) {
            if (a.untaught) {
                out << "********";
            } else {
                out.number(a.value, 0);
            }
            out << " " << unit_text(a.unit);
        };
        for (const auto& p : prog.positions) {
            if (!listed(p.number)) continue;
            out << "  ";
            append_point_name(out, &p, p.number);
            out << "\n";
            for (const auto& g : p.groups) {
                out << "    GP" << g.group << "  UF ";
                frame_number(g.uframe);
                out << "  UT ";
                frame_number(g.utool);
                // an untaught group names its "********" axes; one with some taught values shows them
                const std::vector<std::string> untaught = untaught_axes(g);
                const std::size_t axes = (g.representation == fanuc::Representation::Cartesian ? 6 : g.joints.size()) +
                                         g.extended_axes.size();
                const bool some_taught = !g.taught && untaught.size() < axes;
                if (!g.taught && !some_taught) {
                    out << "  untaught: " << join_strings(untaught) << "\n";
                    continue;
                }
                if (g.representation == fanuc::Representation::Cartesian) {
                    if (g.has_config) {
                        append_printable(out << "  CONFIG '", g.config_text);
                        out << "'";
                    }
                    if (!g.name_prefix.empty()) {
                        out << "  (names " << printable(g.name_prefix) << "X..." << printable(g.name_prefix) << "R)";
                    }
                    if (!g.taught) out << "  untaught: " << join_strings(untaught);
                    out << "\n        ";
                    if (g.taught) {
                        out.xyzwpr(g.xyzwpr);
                    } else {
                        out << xyzwpr_text_untaught(g);
                    }
                } else {
                    out << "  joint";
                    if (!g.taught) out << "  untaught: " << join_strings(untaught);
                    out << "\n        ";
                    for (std::size_t k = 0; k < g.joints.size(); ++k) {
                        out << (k > 0 ? "  " : "") << "J" << k + 1 << " ";
                        value(g.joints[k]);
                    }
                }
                for (std::size_t k = 0; k < g.extended_axes.size(); ++k) {
                    out << "  E" << k + 1 << " ";
                    value(g.extended_axes[k]);
                }
                out << "\n";
            }
        }
    }
    const auto& mismatches = summary.frame_mismatches;
    if (!mismatches.empty() || !inc.empty() || !summary.unused_points.empty() || !summary.undefined_points.empty()) {
        out << "Checks\n";
        const PositionIndex index(prog);
        for (const auto& m : mismatches) {
            const auto& ins = prog.instructions[m.instruction];
            const auto gi = static_cast<std::size_t>(m.group - 1);
            const auto& f = m.uframe ? ins.uframe[gi] : ins.utool[gi];
            out << "  line " << trim_label(line_label(ins.source_line)) << ": " << point_name(index, m.point) << " GP"
                << m.group << " is taught with " << (m.uframe ? "UF " : "UT ") << m.point_frame << " but "
                << (m.uframe ? "UFRAME_NUM=" : "UTOOL_NUM=") << m.active_frame << " is active (set at line "
                << trim_label(line_label(f.set_at_line)) << "): the controller refuses to run it\n";
        }
        if (!inc.empty()) {
            out << "  used by INC motions (values are increments, shifts skip them):";
            for (int n : inc) out << " P[" << n << "]";
            out << "\n";
        }
        if (!summary.undefined_points.empty()) {
            out << "  used by a motion but missing in /POS:";
            for (int n : summary.undefined_points) out << " P[" << n << "]";
            out << "\n";
        }
        if (!summary.unused_points.empty()) {
            out << "  in /POS but used by no motion:";
            for (int n : summary.unused_points) out << " P[" << n << "]";
            out << "\n";
        }
    }
}

}  // namespace

void add_ls_info_command(CLI::App& ls, Action& action) {
    auto o = std::make_shared<InfoOptions>();
    CLI::App* s = ls.add_subcommand("info",
                                    "Show a program: groups, points (Cartesian / joint / untaught), UF/UT "
                                    "used, motion lines with their active UF/UT and offsets; reads only");
    s->add_option("FILE", o->file, "The .LS program")->required();
    s->add_option("--points", o->points,
                  "List only these points, e.g. 1-20,25 (a list that matches no point is an error)")
        ->type_name("LIST");
    s->add_flag("--brief", o->brief, "Summary only (no motion and point lists)");
    s->add_flag("--json", o->json, "Print JSON instead of text");
    s->add_flag("--csv", o->csv,
                "Print the points (those of --points) as CSV: point,comment,group,representation,taught,uf,ut,config,"
                "x,y,z,w,p,r,j1..j9,e1..e3, the values as read in full precision");
    s->footer(
        "Example: cellframe ls info PICK.LS\n"
        "Example: cellframe ls info PICK.LS --points 1-20 --csv > points.csv");
    s->callback([&action, o] {
        action = [o] {
            refuse_csv_with_json(o->csv, o->json);
            run_info(*o);
        };
    });
}

}  // namespace cellframe::cli
