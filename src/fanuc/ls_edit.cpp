// .LS editing (include/cellframe/fanuc/ls_edit.hpp): point lists and selections, the checks before
// an edit (summarize_selection, check_selection), edit_points (the one loop every edit goes
// through: select, skip with a reason, transform, keep the bytes of what prints the same) and the
// edits built on it — shift, tool_shift, reexpress. The calibration and cell-transfer edits are in
// ls_workflows.cpp.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cellframe/core/error.hpp"
#include "cellframe/core/pose.hpp"
#include "cellframe/fanuc/ls.hpp"
#include "cellframe/fanuc/ls_edit.hpp"
#include "cellframe/frames/frame_table.hpp"
#include "cellframe/frames/point.hpp"
#include "ls_internal.hpp"

namespace cellframe::fanuc {

using ls_internal::parse_uint;
using ls_internal::prints_same_as_written;
using ls_internal::trim;

namespace {

/// True when the rotations agree within unchanged_pose_tolerance: every rotation-matrix entry
/// within the tolerance taken as degrees (an entry moves by at most the rotation angle in
/// radians). No trigonometry: this runs for every edited point.
bool nearly_same_rotation(const Pose& a, const Pose& b) noexcept {
    return (a.rotation() - b.rotation()).cwiseAbs().maxCoeff() <= deg_to_rad(unchanged_pose_tolerance);
}

/// True when the poses agree within unchanged_pose_tolerance: every translation component in mm
/// and the rotation as nearly_same_rotation.
bool nearly_same_pose(const Pose& a, const Pose& b) noexcept {
    return (a.translation() - b.translation()).cwiseAbs().maxCoeff() <= unchanged_pose_tolerance &&
           nearly_same_rotation(a, b);
}

/// The x y z w p r to write for an edited pose whose input was `current` (the group's values;
/// `as_read` the values read from the file, or `current` for a group not read from one).
/// An unchanged orientation keeps its W, P, R exactly, so they print as before whatever the
/// translation did (also at P = ±90, where Pose::xyzwpr() would move W into R). A changed one
/// is the equivalent W, P, R nearest the values as read (Pose::xyzwpr_near): same P branch,
/// same side of ±180, the same W at the gimbal, so that a shift and its inverse give the text back.
Xyzwpr written_xyzwpr(const Pose& edited, const Pose& input, const Xyzwpr& current, const Xyzwpr& as_read) {
    if (nearly_same_rotation(edited, input)) {
        const Eigen::Vector3d& t = edited.translation();
        return {t.x(), t.y(), t.z(), current.w, current.p, current.r};
    }
    return edited.xyzwpr_near(as_read);
}

/// The edit of shift and tool_shift: uf_T_tool' = left · uf_T_tool (left given) or uf_T_tool ·
/// right. Nothing else of the point changes, so edit_points_with takes a shorter path for it than
/// for a CartesianEdit: no CartesianPoint built and copied (its vector and comment), no call through
/// std::function, and of the group only X Y Z W P R compared and written.
struct PoseProduct {
    const Pose* left = nullptr;
    const Pose* right = nullptr;
    [[nodiscard]] Pose apply(const Pose& uf_T_tool) const {
        return left != nullptr ? *left * uf_T_tool : uf_T_tool * *right;
    }
};

/// The uf_T_tool of a taught Cartesian group, checked as to_cartesian_point checks it (the same
/// errors and messages: a value beyond the plausibility limits, a non-finite or implausible
/// extended axis, "GPg of P[n]: ..."), without building the CartesianPoint.
Pose point_pose(const Position& position, const PositionGroup& group) {
    try {
        Pose uf_T_tool = Pose::from_xyzwpr(group.xyzwpr);
        if (!group.extended_axes.empty()) {
            std::vector<double> axes;
            axes.reserve(group.extended_axes.size());
            for (const auto& e : group.extended_axes) axes.push_back(e.value);
            detail::require_axis_values(axes, "extended axis E");
        }
        return uf_T_tool;
    } catch (const Error& e) {
        throw Error(e.code(), detail::message("GP", group.group, " of P[", position.number, "]: ", e.what()));
    }
}

bool in_ranges(const std::vector<NumberRange>& ranges, int n) {
    for (const auto& r : ranges) {
        if (n >= r.first && n <= r.last) return true;
    }
    return false;
}

}  // namespace

// ---- public: selections and reports ---------------------------------------------------------

std::vector<NumberRange> parse_point_numbers(std::string_view text) {
    std::vector<NumberRange> out;
    const std::string original(text);
    auto bad = [&](std::string_view why) -> Error {
        return Error(ErrorCode::InvalidArgument,
                     detail::message("the point list '", original, "' ", why,
                                     ": write numbers and ranges separated by commas, e.g. 1-20,25"));
    };
    if (trim(text).empty()) throw bad("is empty");
    std::size_t i = 0;
    while (true) {
        const std::size_t comma = text.find(',', i);
        const std::string_view item =
            trim(text.substr(i, comma == std::string_view::npos ? std::string_view::npos : comma - i));
        if (item.empty()) throw bad("has an empty item");
        const std::size_t dash = item.find('-');
        NumberRange r;
        if (dash == std::string_view::npos) {
            const auto n = parse_uint(item);
            if (!n) throw bad(detail::message("has '", item, "', which is not a point number"));
            r = {*n, *n};
        } else {
            const auto a = parse_uint(trim(item.substr(0, dash)));
            const auto b = parse_uint(trim(item.substr(dash + 1)));
            if (!a || !b) throw bad(detail::message("has '", item, "', which is not a range like 1-20"));
            if (*b < *a) throw bad(detail::message("has the range '", item, "', which runs backwards"));
            r = {*a, *b};
        }
        out.push_back(r);
        if (comma == std::string_view::npos) break;
        i = comma + 1;
    }
    return out;
}

bool PointSelection::matches(const Position& position, const PositionGroup& group) const {
    if (!groups.empty() && std::find(groups.begin(), groups.end(), group.group) == groups.end()) return false;
    if (uframe && group.uframe != uframe) return false;
    if (utool && group.utool != utool) return false;
    if (!numbers.empty() && !in_ranges(numbers, position.number)) return false;
    return true;
}

bool PointSelection::filtered() const noexcept {
    return !groups.empty() || uframe.has_value() || utool.has_value() || !numbers.empty();
}

// ---- public: the checks before an edit ------------------------------------------------------

namespace {

/// A small set of frame or group numbers gathered over every group of a program: a program uses
/// a handful, so a linear search (the last one first) beats a tree for 100,000 points.
struct SmallCounts {
    std::vector<std::pair<int, std::size_t>> items;
    void add(int n) {
        if (!items.empty() && items.back().first == n) {
            ++items.back().second;
            return;
        }
        for (auto& [k, c] : items) {
            if (k == n) {
                ++c;
                return;
            }
        }
        items.emplace_back(n, 1);
    }
    [[nodiscard]] std::set<int> keys() const {
        std::set<int> out;
        for (const auto& [k, c] : items) out.insert(k);
        return out;
    }
    [[nodiscard]] std::map<int, std::size_t> counts() const { return {items.begin(), items.end()}; }
};

/// summarize_selection with the program's INC points given; `holdings` false leaves groups,
/// uframes and utools empty (they are needed for a message only).
SelectionSummary summarize(const Program& program, const PointSelection& selection, const std::vector<int>& incremental,
                           bool holdings) {
    SelectionSummary s;
    SmallCounts groups, uframes, utools, edited_uframes, edited_utools;
    s.positions = program.positions.size();
    bool first = true;
    for (const auto& pos : program.positions) {
        if (first || pos.number < s.first_point) s.first_point = pos.number;
        if (first || pos.number > s.last_point) s.last_point = pos.number;
        first = false;
        // the frames of this position's transformed groups, each counted once per position
        int ufs[max_motion_groups];
        int uts[max_motion_groups];
        std::size_t n_uf = 0;
        std::size_t n_ut = 0;
        const bool inc = !incremental.empty() && std::binary_search(incremental.begin(), incremental.end(), pos.number);
        for (const auto& g : pos.groups) {
            if (holdings) {
                groups.add(g.group);
                if (g.uframe) uframes.add(*g.uframe);
                if (g.utool) utools.add(*g.utool);
            }
            if (!selection.matches(pos, g)) continue;
            ++s.matched;
            const bool transformed = g.taught && g.representation == Representation::Cartesian &&
                                     (!inc || selection.include_incremental) &&
                                     (g.name_prefix.empty() || selection.include_prefixed_names);
            if (!transformed) continue;
            const int uf = g.uframe.value_or(0);
            const int ut = g.utool.value_or(0);
            if (std::find(ufs, ufs + n_uf, uf) == ufs + n_uf && n_uf < max_motion_groups) ufs[n_uf++] = uf;
            if (std::find(uts, uts + n_ut, ut) == uts + n_ut && n_ut < max_motion_groups) uts[n_ut++] = ut;
        }
        for (std::size_t k = 0; k < n_uf; ++k) edited_uframes.add(ufs[k]);
        for (std::size_t k = 0; k < n_ut; ++k) edited_utools.add(uts[k]);
    }
    s.groups = groups.keys();
    s.uframes = uframes.keys();
    s.utools = utools.keys();
    s.edited_uframes = edited_uframes.counts();
    s.edited_utools = edited_utools.counts();
    return s;
}

}  // namespace

SelectionSummary summarize_selection(const Program& program, const PointSelection& selection) {
    return summarize(program, selection, incremental_points(program), true);
}

namespace {

/// "points 1-20,25, GP1,2, UF 3, UT 24": the filters of a selection.
std::string selection_text(const PointSelection& sel) {
    std::string out;
    auto add = [&](const std::string& piece) { out += (out.empty() ? "" : ", ") + piece; };
    if (!sel.numbers.empty()) {
        std::string list;
        for (const auto& r : sel.numbers) {
            list += (list.empty() ? "" : ",") + std::to_string(r.first);
            if (r.last != r.first) list += "-" + std::to_string(r.last);
        }
        add("points " + list);
    }
    if (!sel.groups.empty()) {
        std::string list;
        for (int g : sel.groups) list += (list.empty() ? "GP" : ",") + std::to_string(g);
        add(list);
    }
    if (sel.uframe) add("UF " + std::to_string(*sel.uframe));
    if (sel.utool) add("UT " + std::to_string(*sel.utool));
    return out;
}

std::string join_numbers(const std::set<int>& s) {
    std::string out;
    for (int v : s) out += (out.empty() ? "" : ", ") + std::to_string(v);
    return out;
}

/// "UF 0 (12 points), UF 1 (40), UF 3 (1)".
std::string count_text(const std::map<int, std::size_t>& counts, std::string_view frame) {
    std::string out;
    for (const auto& [n, count] : counts) {
        out += detail::message(out.empty() ? "" : ", ", frame, " ", n, " (", count,
                               out.empty() ? (count == 1 ? " point" : " points") : "", ")");
    }
    return out;
}

/// check_selection with the program's INC points given; returns the summary (without what the
/// program holds).
SelectionSummary check(const Program& program, const PointSelection& selection, FrameScope scope,
                       const std::vector<int>& incremental) {
    SelectionSummary s = summarize(program, selection, incremental, false);
    if (selection.filtered() && s.matched == 0) {
        s = summarize(program, selection, incremental, true);  // what the program holds, for the message
        if (s.positions == 0) {
            detail::fail(ErrorCode::NotFound, "the selection (", selection_text(selection),
                         ") matches no point: the program '", program.name, "' has no positions");
        }
        detail::fail(ErrorCode::NotFound, "the selection (", selection_text(selection),
                     ") matches no point of the program '", program.name, "': it holds ", s.positions,
                     s.positions == 1 ? " position" : " positions", ", P[", s.first_point, "] to P[", s.last_point,
                     "], in UF ", s.uframes.empty() ? std::string("F (untaught)") : join_numbers(s.uframes),
                     " with UT ", s.utools.empty() ? std::string("F (untaught)") : join_numbers(s.utools),
                     ", groups GP", join_numbers(s.groups), "; select what the program holds");
    }
    if (selection.all_frames) return s;
    if (scope == FrameScope::OneUframe && s.edited_uframes.size() > 1) {
        detail::fail(ErrorCode::Ambiguous, "the selected points lie in ", s.edited_uframes.size(),
                     " user frames: ", count_text(s.edited_uframes, "UF"),
                     "; a moved fixture is one UF: select one (PointSelection::uframe), or set "
                     "PointSelection::all_frames to apply the same offset in each");
    }
    if (scope == FrameScope::OneUtool && s.edited_utools.size() > 1) {
        detail::fail(ErrorCode::Ambiguous, "the selected points use ", s.edited_utools.size(),
                     " tools: ", count_text(s.edited_utools, "UT"),
                     "; a changed tool is one UT: select one (PointSelection::utool), or set "
                     "PointSelection::all_frames to apply the same correction with each");
    }
    return s;
}

/// Refuses (Error(OutOfRange)) points whose UF or UT the frame table cannot hold, before reexpress
/// edits anything: the message says which points, the table's range and why it is limited.
void check_in_table(const SelectionSummary& s) {
    for (const auto& [uf, n] : s.edited_uframes) {
        if (uf > max_uframe) {
            detail::fail(ErrorCode::OutOfRange, n, n == 1 ? " selected point is" : " selected points are",
                         " taught in UF ", uf, ", but a FrameTable holds UFRAME[0..", max_uframe,
                         "] (the base and FANUC's standard user frames 1..", max_uframe,
                         "): re-expressing needs the frame's value; select the points of other frames");
        }
    }
    for (const auto& [ut, n] : s.edited_utools) {
        if (ut > max_utool) {
            detail::fail(ErrorCode::OutOfRange, n, n == 1 ? " selected point is" : " selected points are",
                         " taught with UT ", ut, ", but a FrameTable holds UTOOL[0..", max_utool,
                         "] (the flange and FANUC's standard tool frames 1..", max_utool,
                         "): re-expressing needs the tool's value; select the points of other tools");
        }
    }
}

}  // namespace

void check_selection(const Program& program, const PointSelection& selection, FrameScope scope) {
    (void)check(program, selection, scope, incremental_points(program));
}

std::string_view to_string(EditStatus status) noexcept {
    switch (status) {
        case EditStatus::Changed: return "Changed";
        case EditStatus::Unchanged: return "Unchanged";
        case EditStatus::Joint: return "Joint";
        case EditStatus::Untaught: return "Untaught";
        case EditStatus::NotSelected: return "NotSelected";
        case EditStatus::Incremental: return "Incremental";
        case EditStatus::PrefixedNames: return "PrefixedNames";
        case EditStatus::Unreachable: return "Unreachable";
        case EditStatus::JointLimit: return "JointLimit";
        case EditStatus::Singular: return "Singular";
        case EditStatus::ConfigChanged: return "ConfigChanged";
    }
    return "Unknown";
}

std::size_t EditReport::count(EditStatus status) const noexcept {
    return static_cast<std::size_t>(
        std::count_if(entries.begin(), entries.end(), [&](const EditEntry& e) { return e.status == status; }));
}

// ---- public: edits ---------------------------------------------------------------------------

namespace {

/// The values an edit replaced, kept while the edit may still be refused (a second frame seen, a
/// point that cannot be written), so that a refusal leaves the program exactly as it was: the
/// original values are put back, bytes and all. A group whose edit changed only X Y Z W P R (every
/// shift and tool_shift) costs 56 bytes: at 100,000 points this is cheaper than a pass of check
/// before the edit, which reads three cache lines of each point.
class Undo {
public:
    Undo(bool on, std::size_t expected) : on_(on) {
        if (on_) poses_.reserve(expected);
    }
    /// Writes `nv` into `g`, keeping what `g` held.
    void write(PositionGroup& g, GroupValues&& nv) {
        GroupValues& current = g;
        if (on_) {
            // only X Y Z W P R differ (GroupValues' operator== covers every other field)
            const Xyzwpr edited = nv.xyzwpr;
            nv.xyzwpr = current.xyzwpr;
            if (nv == current) {
                poses_.emplace_back(&g, current.xyzwpr);
                current.xyzwpr = edited;
                return;
            }
            nv.xyzwpr = edited;
        }
        using std::swap;
        swap(current, nv);  // nv now holds the old values
        if (on_) groups_.emplace_back(&g, std::move(nv));
    }
    /// Writes new X Y Z W P R into `g` (nothing else changes), keeping what `g` held.
    void write_pose(PositionGroup& g, const Xyzwpr& v) {
        if (on_) poses_.emplace_back(&g, g.xyzwpr);
        g.xyzwpr = v;
    }
    /// Writes `comment` into `p`, keeping what `p` held.
    void write_comment(Position& p, const std::string& comment) {
        std::optional<std::string> old = std::exchange(p.comment, comment);
        if (on_) comments_.emplace_back(&p, std::move(old));
    }
    /// Puts every recorded value back (the last change first) and forgets them.
    void restore() noexcept {
        for (auto it = comments_.rbegin(); it != comments_.rend(); ++it) it->first->comment = std::move(it->second);
        for (auto it = groups_.rbegin(); it != groups_.rend(); ++it) {
            static_cast<GroupValues&>(*it->first) = std::move(it->second);
        }
        for (auto it = poses_.rbegin(); it != poses_.rend(); ++it) it->first->xyzwpr = it->second;
        comments_.clear();
        groups_.clear();
        poses_.clear();
    }

private:
    bool on_;
    std::vector<std::pair<PositionGroup*, Xyzwpr>> poses_;  // only X Y Z W P R changed
    std::vector<std::pair<PositionGroup*, GroupValues>> groups_;
    std::vector<std::pair<Position*, std::optional<std::string>>> comments_;
};

/// edit_points with the program's INC points (incremental_points) given, and check_selection's
/// rules for `scope` when `checked`: made in the edit's own pass over the points instead of a pass
/// before it (at 100,000 points a pass costs ~5 ms of the ~43 ms a shift takes, memory-bound). The
/// frames of the transformed groups are compared as the pass goes; at the first group in a second
/// UF (UT) the groups already edited are restored (Undo) and check() throws the refusal with the
/// count per frame. With a frame rule to keep, a throw of the edit itself (a value beyond the
/// limits) restores the program too. A selection whose filters matched nothing has changed nothing,
/// and is refused after the pass.
EditReport edit_points_with(Program& program, const PointSelection& selection, const CartesianEdit& cartesian,
                            const JointEdit& joint, const std::vector<int>& incremental, bool checked, FrameScope scope,
                            const PoseProduct* product = nullptr) {
    const bool one_frame = checked && !selection.all_frames && scope != FrameScope::Any;
    Undo undo(one_frame, program.positions.size());
    std::optional<int> first_frame;  // the UF (UT) of the first transformed group, for one_frame
    std::size_t matched = 0;
    EditReport report;
    report.entries.reserve(program.positions.size());  // one group per position in most programs
    try {
        for (auto& pos : program.positions) {
            for (auto& g : pos.groups) {
                EditEntry& e = report.entries.emplace_back();  // filled in place (on a throw the report is dropped)
                e.point = pos.number;
                e.group = g.group;
                if (!selection.matches(pos, g)) {
                    e.status = EditStatus::NotSelected;
                    e.reason = "outside the selection";
                    continue;
                }
                ++matched;
                if (!g.taught) {
                    e.status = EditStatus::Untaught;
                    e.reason = "untaught (values ******** or UF/UT F): there is nothing to transform";
                } else if (std::binary_search(incremental.begin(), incremental.end(), pos.number) &&
                           !selection.include_incremental) {
                    e.status = EditStatus::Incremental;
                    e.reason =
                        "used by an INC motion: its values are an increment, not a pose (include_incremental "
                        "edits it anyway)";
                } else if (g.representation == Representation::Joint) {
                    if (!joint) {
                        e.status = EditStatus::Joint;
                        e.reason =
                            "a joint point: a Cartesian edit leaves it unchanged (give a joint edit, e.g. "
                            "through kinematics)";
                    } else {
                        const JointPoint in = to_joint_point(pos, g);
                        const JointPoint out = joint(in);
                        if (out.joints.size() != in.joints.size() ||
                            out.extended_axes.size() != in.extended_axes.size()) {
                            detail::fail(ErrorCode::SizeMismatch, "the joint edit of P[", pos.number, "] GP", g.group,
                                         " returned ", out.joints.size(), " joints and ", out.extended_axes.size(),
                                         " extended axes for ", in.joints.size(), " and ", in.extended_axes.size(),
                                         ": an edit must keep the number of axes");
                        }
                        validate(out);
                        GroupValues nv = g;
                        for (std::size_t k = 0; k < out.joints.size(); ++k) nv.joints[k].value = out.joints[k];
                        for (std::size_t k = 0; k < out.extended_axes.size(); ++k)
                            nv.extended_axes[k].value = out.extended_axes[k];
                        const bool comment_changed = out.comment != in.comment;
                        if (prints_same_as_written(nv, g) && !comment_changed) {
                            e.status = EditStatus::Unchanged;
                        } else {
                            undo.write(g, std::move(nv));
                            if (comment_changed) undo.write_comment(pos, out.comment);
                            e.status = EditStatus::Changed;
                        }
                    }
                } else if (!g.name_prefix.empty() && !selection.include_prefixed_names) {
                    e.status = EditStatus::PrefixedNames;
                    e.reason =
                        "written with RX..RR names, whose frame meaning is not documented (include_prefixed_names "
                        "edits it anyway)";
                } else {
                    if (one_frame) {
                        const int frame = scope == FrameScope::OneUframe ? g.uframe.value_or(0) : g.utool.value_or(0);
                        if (!first_frame) {
                            first_frame = frame;
                        } else if (frame != *first_frame) {
                            undo.restore();
                            (void)check(program, selection, scope, incremental);  // throws Ambiguous, counted
                            detail::fail(ErrorCode::Ambiguous, "the selected points lie in more than one ",
                                         scope == FrameScope::OneUframe ? "user frame" : "tool",
                                         " (internal: check_selection did not refuse them)");
                        }
                    }
                    if (product != nullptr) {
                        // shift / tool_shift: what the CartesianEdit path below does for an edit that
                        // changes uf_T_tool only, each check in the same order with the same message
                        const Pose in = point_pose(pos, g);
                        const Pose out = product->apply(in);
                        if (g.uframe.value_or(0) < 0 || g.utool.value_or(0) < 0) {
                            detail::fail(ErrorCode::OutOfRange, "the edit of P[", pos.number, "] GP", g.group,
                                         " returned UF ", g.uframe.value_or(0), " and UT ", g.utool.value_or(0),
                                         ": frame numbers are 0 or more");
                        }
                        detail::require_lengths(out.translation(), "the position of the point (uf_T_tool)");
                        e.before = g.xyzwpr;
                        if (nearly_same_pose(out, in)) {
                            e.status = EditStatus::Unchanged;
                        } else {
                            const Xyzwpr v =
                                written_xyzwpr(out, in, g.xyzwpr, g.raw.empty() ? g.xyzwpr : g.original.xyzwpr);
                            if (ls_internal::prints_same_xyzwpr_as_written(v, g)) {
                                e.status = EditStatus::Unchanged;
                            } else {
                                undo.write_pose(g, v);
                                e.status = EditStatus::Changed;
                            }
                        }
                        e.after = g.xyzwpr;
                        continue;
                    }
                    const CartesianPoint in = to_cartesian_point(pos, g);
                    const CartesianPoint out = cartesian(in);
                    if (out.extended_axes.size() != in.extended_axes.size()) {
                        detail::fail(ErrorCode::SizeMismatch, "the edit of P[", pos.number, "] GP", g.group,
                                     " returned ", out.extended_axes.size(), " extended axes for ",
                                     in.extended_axes.size(), ": an edit must keep the number of extended axes");
                    }
                    if (out.uframe < 0 || out.utool < 0) {
                        detail::fail(ErrorCode::OutOfRange, "the edit of P[", pos.number, "] GP", g.group,
                                     " returned UF ", out.uframe, " and UT ", out.utool,
                                     ": frame numbers are 0 or more");
                    }
                    validate(out);
                    e.before = g.xyzwpr;
                    const bool same_pose = nearly_same_pose(out.uf_T_tool, in.uf_T_tool);
                    GroupValues nv = g;
                    if (!same_pose) {
                        nv.xyzwpr = written_xyzwpr(out.uf_T_tool, in.uf_T_tool, g.xyzwpr,
                                                   g.raw.empty() ? g.xyzwpr : g.original.xyzwpr);
                    }
                    nv.uframe = out.uframe;
                    nv.utool = out.utool;
                    if (g.config_parsed) nv.config = out.config;
                    for (std::size_t k = 0; k < out.extended_axes.size(); ++k)
                        nv.extended_axes[k].value = out.extended_axes[k];
                    const bool comment_changed = out.comment != in.comment;
                    if (prints_same_as_written(nv, g) && !comment_changed) {
                        e.status = EditStatus::Unchanged;
                    } else {
                        undo.write(g, std::move(nv));
                        if (comment_changed && (pos.comment || !out.comment.empty())) {
                            undo.write_comment(pos, out.comment);
                        }
                        e.status = EditStatus::Changed;
                    }
                    e.after = g.xyzwpr;
                }
            }
        }
    } catch (...) {
        undo.restore();  // nothing when one_frame is off: the program may be partly edited then
        throw;
    }
    if (checked && selection.filtered() && matched == 0) {
        (void)check(program, selection, scope, incremental);  // throws NotFound with what the program holds
    }
    return report;
}

}  // namespace

EditReport edit_points(Program& program, const PointSelection& selection, const CartesianEdit& cartesian,
                       const JointEdit& joint) {
    return edit_points_with(program, selection, cartesian, joint, incremental_points(program), false, FrameScope::Any);
}

EditReport shift(Program& program, const Pose& offset, const PointSelection& selection) {
    const PoseProduct product{&offset, nullptr};  // uf_T_tool' = offset · uf_T_tool
    return edit_points_with(program, selection, {}, {}, incremental_points(program), true, FrameScope::OneUframe,
                            &product);
}

EditReport tool_shift(Program& program, const Pose& right, const PointSelection& selection) {
    const PoseProduct product{nullptr, &right};  // uf_T_tool' = uf_T_tool · right
    return edit_points_with(program, selection, {}, {}, incremental_points(program), true, FrameScope::OneUtool,
                            &product);
}

EditReport reexpress(Program& program, int new_uframe, int new_utool, const FrameTable& frames,
                     const PointSelection& selection) {
    (void)frames.uframe(new_uframe);  // OutOfRange before anything is edited
    (void)frames.utool(new_utool);
    const std::vector<int> incremental = incremental_points(program);
    check_in_table(check(program, selection, FrameScope::Any, incremental));
    return edit_points_with(
        program, selection,
        [&](const CartesianPoint& p) { return cellframe::reexpress(p, new_uframe, new_utool, frames); }, {},
        incremental, false, FrameScope::Any);
}

}  // namespace cellframe::fanuc
