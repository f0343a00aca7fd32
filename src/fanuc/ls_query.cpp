// .LS queries (include/cellframe/fanuc/ls.hpp): lookups in the model, /ATTR helpers, the /MN facts
// frame math needs (frame mismatches, INC points), the summary of `cellframe ls info`, and a
// group as the library's point types.

#include <algorithm>
#include <array>
#include <cstddef>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cellframe/core/error.hpp"
#include "cellframe/core/pose.hpp"
#include "cellframe/fanuc/ls.hpp"
#include "cellframe/frames/point.hpp"
#include "ls_internal.hpp"

namespace cellframe::fanuc {

// ---- public: lookups -------------------------------------------------------------------------

const PositionGroup* Position::group(int gp) const noexcept {
    for (const auto& g : groups) {
        if (g.group == gp) return &g;
    }
    return nullptr;
}

PositionGroup* Position::group(int gp) noexcept {
    for (auto& g : groups) {
        if (g.group == gp) return &g;
    }
    return nullptr;
}

const Position* Program::find_position(int number) const noexcept {
    for (const auto& p : positions) {
        if (p.number == number) return &p;
    }
    return nullptr;
}

Position* Program::find_position(int number) noexcept {
    for (auto& p : positions) {
        if (p.number == number) return &p;
    }
    return nullptr;
}

// ---- public: /ATTR ---------------------------------------------------------------------------

std::string canonical_attribute_key(std::string_view key) {
    struct Alias {
        std::string_view localised;
        std::string_view canonical;
    };
    // German controller exports (R-30iA/iB, "EIGN." etc.), see docs/fanuc-ls.md for the sources.
    static constexpr Alias aliases[] = {
        {"EIGN.", "OWNER"},
        {"KOMMENTAR", "COMMENT"},
        {"PROG_GR\xC3\x96\xC3\x9F"
         "E",
         "PROG_SIZE"},  // PROG_GRÖßE, UTF-8
        {"PROG_GR\xD6\xDF"
         "E",
         "PROG_SIZE"},                        // PROG_GRÖßE, ISO-8859-1
        {"PROG_GR\xC3\x96SSE", "PROG_SIZE"},  // PROG_GRÖSSE, UTF-8
        {"PROG_GR\xD6SSE", "PROG_SIZE"},      // PROG_GRÖSSE, ISO-8859-1
        {"ERSTELL", "CREATE"},
        {"GE\xC3\x84NDERT", "MODIFIED"},  // GEÄNDERT, UTF-8
        {"GE\xC4NDERT", "MODIFIED"},      // GEÄNDERT, ISO-8859-1
        {"DATEI_NAME", "FILE_NAME"},
        {"ZEILEN", "LINE_COUNT"},
        {"SPEICHERGR.", "MEMORY_SIZE"},
        {"SCHUTZ", "PROTECT"},
        {"STACK_GR\xC3\x96\xC3\x9F"
         "E",
         "STACK_SIZE"},
        {"STACK_GR\xD6\xDF"
         "E",
         "STACK_SIZE"},
        {"ZEITSCHEIBE", "TIME_SLICE"},
        {"BUSY_LAMP_AUS", "BUSY_LAMP_OFF"},
        {"ABORT_ANFRAGE", "ABORT_REQUEST"},
        {"HALT_ANFRAGE", "PAUSE_REQUEST"},
        {"DEFAULT_GRUP", "DEFAULT_GROUP"},
        {"KONTROLLCODE", "CONTROL_CODE"},
    };
    for (const auto& a : aliases) {
        if (key == a.localised) return std::string(a.canonical);
    }
    return std::string(key);
}

std::optional<std::string> attribute_value(const Program& program, std::string_view canonical_key) {
    for (const auto& a : program.attributes) {
        if (canonical_attribute_key(a.key) == canonical_key) return a.value;
    }
    return std::nullopt;
}

std::optional<std::string> program_comment(const Program& program) {
    auto v = attribute_value(program, "COMMENT");
    if (!v) return std::nullopt;
    std::string_view s = *v;
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
    return std::string(s);
}

std::optional<std::array<bool, max_motion_groups>> default_group(const Program& program) {
    const auto v = attribute_value(program, "DEFAULT_GROUP");
    if (!v) return std::nullopt;
    std::array<bool, max_motion_groups> flags{};
    std::size_t k = 0;
    for (char c : *v) {
        if (ls_internal::is_blank(c) || c == ',') continue;
        if (k >= flags.size() || (c != '1' && c != '*')) return std::nullopt;
        flags[k++] = c == '1';
    }
    if (k != flags.size()) return std::nullopt;
    return flags;
}

// ---- public: /MN helpers ---------------------------------------------------------------------

std::vector<FrameMismatch> find_frame_mismatches(const Program& program) {
    // the positions by number: a sorted vector (stable, so the first of a number used twice wins),
    // not a hash map of 100,000 separately allocated nodes; in file order it is usually sorted
    std::vector<std::pair<int, const Position*>> by_number;
    by_number.reserve(program.positions.size());
    for (const auto& p : program.positions) by_number.emplace_back(p.number, &p);
    const auto number_less = [](const auto& a, const auto& b) { return a.first < b.first; };
    if (!std::is_sorted(by_number.begin(), by_number.end(), number_less)) {
        std::stable_sort(by_number.begin(), by_number.end(), number_less);
    }
    std::vector<FrameMismatch> out;
    for (std::size_t i = 0; i < program.instructions.size(); ++i) {
        const Instruction& ins = program.instructions[i];
        if (!ins.motion) continue;
        for (const auto& t : ins.motion->targets) {
            if (t.position.kind != PositionRef::Kind::Point || !t.position.index) continue;
            const int n = *t.position.index;
            const auto it = std::lower_bound(by_number.begin(), by_number.end(), n,
                                             [](const auto& entry, int number) { return entry.first < number; });
            if (it == by_number.end() || it->first != n) continue;
            for (const auto& g : it->second->groups) {
                // joint positions need no frame conversion: their UF/UT numbers are not checked
                if (g.representation != Representation::Cartesian || g.group < 1 || g.group > max_motion_groups)
                    continue;
                const auto gi = static_cast<std::size_t>(g.group - 1);
                const ActiveFrame& uf = ins.uframe[gi];
                const ActiveFrame& ut = ins.utool[gi];
                if (g.uframe && uf.state == ActiveFrame::State::Number && *g.uframe != uf.number) {
                    out.push_back(FrameMismatch{i, it->second->number, g.group, true, *g.uframe, uf.number});
                }
                if (g.utool && ut.state == ActiveFrame::State::Number && *g.utool != ut.number) {
                    out.push_back(FrameMismatch{i, it->second->number, g.group, false, *g.utool, ut.number});
                }
            }
        }
    }
    return out;
}

namespace {

/// The content of an /MN line after its first ':' ("" without one).
std::string_view mn_content(const Program& program, std::size_t mn_line) noexcept {
    if (mn_line >= program.mn_lines.size()) return {};
    const std::string_view t = program.mn_lines[mn_line].text;
    const std::size_t colon = t.find(':');
    return colon == std::string_view::npos ? std::string_view() : t.substr(colon + 1);
}

}  // namespace

std::string_view instruction_text(const Program& program, const Instruction& instruction) noexcept {
    return mn_content(program, instruction.first_mn_line);
}

std::string_view set_by_text(const Program& program, const ActiveFrame& frame) noexcept {
    if (frame.state == ActiveFrame::State::NotSet) return {};
    return ls_internal::trim(mn_content(program, frame.set_by_line));
}

std::vector<int> incremental_points(const Program& program) {
    std::vector<int> out;
    for (const auto& ins : program.instructions) {
        if (!ins.motion || !ins.motion->incremental) continue;
        for (const auto& t : ins.motion->targets) {
            if (t.position.kind == PositionRef::Kind::Point && t.position.index) out.push_back(*t.position.index);
        }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

ProgramSummary summarize(const Program& program) {
    ProgramSummary s;
    s.positions = program.positions.size();
    s.instructions = program.instructions.size();
    std::array<GroupSummary, max_motion_groups> groups{};
    std::array<bool, max_motion_groups> present{};
    std::vector<int> defined;
    defined.reserve(program.positions.size());
    for (const auto& p : program.positions) {
        defined.push_back(p.number);
        for (const auto& g : p.groups) {
            if (g.group < 1 || g.group > max_motion_groups) continue;
            const auto gi = static_cast<std::size_t>(g.group - 1);
            present[gi] = true;
            GroupSummary& gs = groups[gi];
            if (!g.taught) {
                ++gs.untaught;
                continue;
            }
            (g.representation == Representation::Cartesian ? gs.cartesian : gs.joint) += 1;
            // runs of points share their frames: keep one pair per run (sorted and unique below)
            const std::pair<int, int> frames{*g.uframe, *g.utool};
            if (gs.frames.empty() || gs.frames.back() != frames) gs.frames.push_back(frames);
        }
    }
    for (std::size_t gi = 0; gi < groups.size(); ++gi) {
        if (!present[gi]) continue;
        GroupSummary gs = std::move(groups[gi]);
        gs.group = static_cast<int>(gi) + 1;
        std::sort(gs.frames.begin(), gs.frames.end());
        gs.frames.erase(std::unique(gs.frames.begin(), gs.frames.end()), gs.frames.end());
        s.groups.push_back(std::move(gs));
    }
    std::vector<int> used;
    for (const auto& ins : program.instructions) {
        if (!ins.motion) continue;
        const Motion& m = *ins.motion;
        ++s.motions;
        bool reg = false, pal = false, off = false, tool = false, vis = false;
        for (const auto& t : m.targets) {
            if (t.position.kind == PositionRef::Kind::Register) reg = true;
            if (t.position.kind == PositionRef::Kind::Palletizing) pal = true;
            if (t.position.kind == PositionRef::Kind::Point && t.position.index) used.push_back(*t.position.index);
            for (const auto& o : t.offsets) {
                off = off || o.kind == MotionOffset::Kind::Offset;
                tool = tool || o.kind == MotionOffset::Kind::ToolOffset;
                vis = vis || o.kind == MotionOffset::Kind::VisionOffset;
            }
        }
        s.register_motions += reg ? 1 : 0;
        s.palletizing_motions += pal ? 1 : 0;
        s.offset_motions += off ? 1 : 0;
        s.tool_offset_motions += tool ? 1 : 0;
        s.vision_offset_motions += vis ? 1 : 0;
        s.incremental_motions += m.incremental ? 1 : 0;
    }
    // in file order these are usually sorted already: check first (a linear pass)
    if (!std::is_sorted(defined.begin(), defined.end())) std::sort(defined.begin(), defined.end());
    if (!std::is_sorted(used.begin(), used.end())) std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    std::set_difference(defined.begin(), defined.end(), used.begin(), used.end(), std::back_inserter(s.unused_points));
    std::set_difference(used.begin(), used.end(), defined.begin(), defined.end(),
                        std::back_inserter(s.undefined_points));
    s.frame_mismatches = find_frame_mismatches(program);
    return s;
}

// ---- public: points --------------------------------------------------------------------------

CartesianPoint to_cartesian_point(const Position& position, const PositionGroup& group) {
    if (!group.taught) {
        detail::fail(ErrorCode::InvalidArgument, "GP", group.group, " of P[", position.number,
                     "] is untaught (values ******** or UF/UT F): only a taught Cartesian group is a CartesianPoint");
    }
    if (group.representation != Representation::Cartesian) {
        detail::fail(ErrorCode::WrongKind, "GP", group.group, " of P[", position.number,
                     "] is a joint point: only a taught Cartesian group is a CartesianPoint (read it with "
                     "to_joint_point, or convert the joints with the robot's kinematics)");
    }
    CartesianPoint cp;
    cp.uframe = *group.uframe;
    cp.utool = *group.utool;
    cp.config = group.config;
    cp.extended_axes.reserve(group.extended_axes.size());
    for (const auto& e : group.extended_axes) cp.extended_axes.push_back(e.value);
    cp.comment = position.comment.value_or("");
    try {  // values beyond the plausibility limits (or non-finite): refused, naming the point
        cp.uf_T_tool = Pose::from_xyzwpr(group.xyzwpr);
        validate(cp);
    } catch (const Error& e) {
        throw Error(e.code(), detail::message("GP", group.group, " of P[", position.number, "]: ", e.what()));
    }
    return cp;
}

JointPoint to_joint_point(const Position& position, const PositionGroup& group) {
    if (!group.taught) {
        detail::fail(ErrorCode::InvalidArgument, "GP", group.group, " of P[", position.number,
                     "] is untaught (values ******** or UF/UT F): only a taught joint group is a JointPoint");
    }
    if (group.representation != Representation::Joint) {
        detail::fail(ErrorCode::WrongKind, "GP", group.group, " of P[", position.number,
                     "] is a Cartesian point: only a taught joint group is a JointPoint (read it with "
                     "to_cartesian_point)");
    }
    JointPoint jp;
    for (const auto& j : group.joints) jp.joints.push_back(j.value);
    for (const auto& e : group.extended_axes) jp.extended_axes.push_back(e.value);
    jp.comment = position.comment.value_or("");
    try {  // values beyond the plausibility limit (or non-finite): refused, naming the point
        detail::require_axis_values(jp.joints, "joint J");
        detail::require_axis_values(jp.extended_axes, "extended axis E");
    } catch (const Error& e) {
        throw Error(e.code(), detail::message("GP", group.group, " of P[", position.number, "]: ", e.what()));
    }
    return jp;
}

}  // namespace cellframe::fanuc
