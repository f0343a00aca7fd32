// Joint points and extended axes in the .LS edits (include/cellframe/fanuc/ls_edit.hpp, "joint
// points and extended axes"): the shift, tool_shift and transfer overloads with JointEditOptions,
// the axis offsets and their parser.
//
// Every overload runs in three steps, so that a refused edit changes nothing:
//   1. a probe: edit_points with the identity finds the groups the edit visits (its own selection
//      rules: selection, untaught, INC, RX names) without changing anything;
//   2. the plan: options and axis offsets checked against those groups, every joint point of the
//      robot's group solved for its edited pose; a refusal throws here;
//   3. the edit: the Cartesian edit itself (shift, tool_shift or transfer), then the planned joint
//      values and the axis offsets written into the groups the report lists (original bytes kept
//      for whatever prints the same).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "cellframe/cell/cell_transfer.hpp"
#include "cellframe/core/error.hpp"
#include "cellframe/core/format.hpp"
#include "cellframe/core/pose.hpp"
#include "cellframe/fanuc/ls.hpp"
#include "cellframe/fanuc/ls_edit.hpp"
#include "cellframe/frames/frame_table.hpp"
#include "cellframe/frames/point.hpp"
#include "cellframe/kinematics/robot.hpp"
#include "ls_internal.hpp"

namespace cellframe::fanuc {

namespace {

// ---- axis offsets ------------------------------------------------------------------------------

constexpr std::string_view axis_offset_form =
    "write [GPk:]AXIS=VALUE[mm|deg] with AXIS E1..E3 or J1..J9, e.g. E1=+100, GP2:J1=-90deg";

/// "E1", "J2": the axis of an offset without its group.
[[nodiscard]] std::string short_axis_name(const AxisOffset& a) {
    return detail::message(a.kind == AxisOffset::Kind::Extended ? "E" : "J", a.index);
}

/// "GP1:E1".
[[nodiscard]] std::string axis_name(const AxisOffset& a) {
    return detail::message("GP", a.group, ":", short_axis_name(a));
}

[[nodiscard]] std::string_view unit_name(AxisUnit u) noexcept { return u == AxisUnit::Mm ? "mm" : "deg"; }

/// The value of `g` (GroupValues, const or not) an axis offset moves, or nullptr when `g` has no
/// such axis.
template <typename Group>
[[nodiscard]] auto axis_of(Group& g, const AxisOffset& a) noexcept -> decltype(&g.joints[0]) {
    if (a.kind == AxisOffset::Kind::Joint && g.representation != Representation::Joint) return nullptr;
    auto& axes = a.kind == AxisOffset::Kind::Extended ? g.extended_axes : g.joints;
    const auto k = static_cast<std::size_t>(a.index - 1);
    return k < axes.size() ? &axes[k] : nullptr;
}

[[nodiscard]] std::vector<double> values(const std::vector<AxisValue>& v) {
    std::vector<double> out;
    out.reserve(v.size());
    for (const auto& a : v) out.push_back(a.value);
    return out;
}

/// The fields of the options alone: group numbers, axis ranges, finite offsets, one offset per axis,
/// no joint offset of the robot's group.
void check_options(const JointEditOptions& o) {
    if (o.robot_group < 1 || o.robot_group > max_motion_groups) {
        detail::fail(ErrorCode::InvalidArgument, "JointEditOptions::robot_group is ", o.robot_group,
                     ": motion groups are GP1..GP", max_motion_groups);
    }
    for (std::size_t i = 0; i < o.axis_offsets.size(); ++i) {
        const AxisOffset& a = o.axis_offsets[i];
        const int top = a.kind == AxisOffset::Kind::Extended ? 3 : static_cast<int>(max_joints);
        if (a.group < 1 || a.group > max_motion_groups || a.index < 1 || a.index > top) {
            detail::fail(ErrorCode::InvalidArgument, "the axis offset ", i + 1, " names GP", a.group, " ",
                         a.kind == AxisOffset::Kind::Extended ? "E" : "J", a.index, ": groups are GP1..GP",
                         max_motion_groups, ", extended axes E1..E3 and joints J1..J", max_joints);
        }
        if (!std::isfinite(a.offset)) {
            detail::fail(ErrorCode::NonFinite, "the axis offset of ", axis_name(a), " is ", a.offset,
                         ": it must be a finite number");
        }
        if (a.kind == AxisOffset::Kind::Joint && a.group == o.robot_group) {
            detail::fail(ErrorCode::InvalidArgument, "the axis offset ", to_string(a), " moves a joint of GP", a.group,
                         ", the robot's group: its joints follow from the edit of the arm (through the ",
                         "robot model); offset extended axes (E1..E3) or the joints of another group (set ",
                         "robot_group to the arm's group if GP", a.group, " is not the arm)");
        }
        for (std::size_t j = 0; j < i; ++j) {
            const AxisOffset& b = o.axis_offsets[j];
            if (b.group == a.group && b.kind == a.kind && b.index == a.index) {
                detail::fail(ErrorCode::Duplicate, "the axis ", axis_name(a), " has two offsets (", to_string(b),
                             " and ", to_string(a), "): give one offset per axis, their sum if both are meant");
            }
        }
    }
}

// ---- the groups an edit visits -----------------------------------------------------------------

/// A group of the program with its report entry: where it is and how the probe classified it.
struct Visit {
    std::size_t position = 0;  // index into Program::positions
    std::size_t group = 0;     // index into Position::groups
    std::size_t entry = 0;     // index into EditReport::entries
};

/// One joint group the edit passes on (status Joint in the probe), and what the plan made of it.
struct PlannedJoint {
    Visit at;
    bool converted = false;  // robot_group with a robot and an arm edit: solved through the model
    bool left = false;       // left as is entirely (no model, or unsolved and skipped)
    EditStatus status = EditStatus::Joint;
    std::string reason;
    std::vector<double> joints;  // the joints to write (converted and solved)
    std::optional<Pose> before, after;
    std::optional<Config> config, config_after;
};

[[nodiscard]] std::string where(const Program& program, const Visit& v) {
    const Position& p = program.positions[v.position];
    return detail::message("P[", p.number, "] GP", p.groups[v.group].group);
}

/// Calls f(visit) for every group, in the order of the report's entries (one per group of every
/// position, file order), and checks the report matches the program.
template <typename F>
void for_each_entry(const Program& program, const EditReport& report, F&& f) {
    std::size_t e = 0;
    for (std::size_t i = 0; i < program.positions.size(); ++i) {
        const Position& p = program.positions[i];
        for (std::size_t k = 0; k < p.groups.size(); ++k, ++e) {
            if (e >= report.entries.size() || report.entries[e].point != p.number ||
                report.entries[e].group != p.groups[k].group) {
                detail::fail(ErrorCode::InvalidArgument, "internal: the edit report does not list P[", p.number, "] GP",
                             p.groups[k].group, " at entry ", e + 1,
                             ": edit_points must report every group of every position in file order");
            }
            f(Visit{i, k, e});
        }
    }
}

/// True for an entry the Cartesian edit transformed.
[[nodiscard]] bool edited(EditStatus s) noexcept { return s == EditStatus::Changed || s == EditStatus::Unchanged; }

// ---- the arm's edit ------------------------------------------------------------------------------

/// How an edit moves the flange of a joint point of the robot's group: base_T_flange' from
/// base_T_flange, the point's base_T_uf and flange_T_tool (each the identity unless needed) and its
/// UT number. Empty `apply`: the edit does not move the arm.
struct ArmEdit {
    bool needs_uframe = false;
    bool needs_utool = false;
    std::function<Pose(const Pose& base_T_flange, const Pose& base_T_uf, const Pose& flange_T_tool, int utool)> apply;
};

[[nodiscard]] bool is_identity(const Pose& T) noexcept { return T.matrix() == Eigen::Matrix4d::Identity(); }

[[nodiscard]] Joints six(const std::vector<double>& v) {
    Joints q{};
    std::copy_n(v.begin(), 6, q.begin());
    return q;
}

/// The CONFIG letters that differ between two CONFIGs, for a message: "flip F -> N (J5 2.000 ->
/// -2.000), arm B -> T".
[[nodiscard]] std::string letters_change(const Config& a, const Config& b, const Joints& qa, const Joints& qb) {
    std::string s;
    auto add = [&](const std::string& part) { s += (s.empty() ? "" : ", ") + part; };
    if (a.wrist != b.wrist) {
        add(detail::message("flip ", static_cast<char>(a.wrist), " -> ", static_cast<char>(b.wrist), " (J5 ",
                            format_number(qa[4]), " -> ", format_number(qb[4]), ")"));
    }
    if (a.elbow != b.elbow)
        add(detail::message("elbow ", static_cast<char>(a.elbow), " -> ", static_cast<char>(b.elbow)));
    if (a.arm != b.arm) add(detail::message("arm ", static_cast<char>(a.arm), " -> ", static_cast<char>(b.arm)));
    return s;
}

/// "N U T" (the letters of a CONFIG).
[[nodiscard]] std::string letters(const Config& c) {
    return detail::message(static_cast<char>(c.wrist), " ", static_cast<char>(c.elbow), " ", static_cast<char>(c.arm));
}

/// Solves a converted joint point: the inverse-kinematics solution of `target` nearest the original
/// joints q0 (each joint in the 360° turn nearest its original value; the shortest joint move as
/// Robot::solve_nearest measures it), which must have q0's CONFIG letters (those a singularity q0
/// lies at leaves undetermined are not compared), lie within the limits and not become singular.
void solve(const Robot& robot, const Joints& q0, const Pose& target, const SingularityThresholds& th,
           PlannedJoint& out) {
    const IkSolutions all = robot.inverse(target, q0);
    if (all.empty()) {
        out.status = EditStatus::Unreachable;
        try {
            (void)robot.solve_nearest(target, q0);
            out.reason = "the edited pose is unreachable";
        } catch (const Error& e) {
            out.reason = e.what();
        }
        return;
    }
    const auto& m = robot.model();
    const Config c0 = robot.config_of(q0);
    const SingularityDistances d0 = robot.singularity_distances(q0);
    // the letters must be kept; a letter q0's singularity leaves open is not compared. The turn
    // numbers are those of the nearest turn: they step only where a turn joint passes ±180°, a move
    // no larger than the edit asks for (reported through config_after).
    auto same_letters = [&](const Config& c) {
        return (c.wrist == c0.wrist || d0.wrist_deg < th.wrist_deg) &&
               (c.elbow == c0.elbow || d0.elbow_deg < th.elbow_deg) &&
               (c.arm == c0.arm || d0.shoulder_mm < th.shoulder_mm);
    };
    std::optional<Joints> best;
    double best_cost = 0.0;
    bool kept_exists = false;
    for (const IkSolution& s : all) {
        Joints v{};
        double cost = 0.0;
        for (std::size_t i = 0; i < 6; ++i) {
            v[i] = q0[i] + wrap_deg(s.joints_deg[i] - q0[i]);
            cost = std::max(cost, std::abs(v[i] - q0[i]) / m.max_speed_deg_s[i]);
        }
        if (same_letters(s.config)) kept_exists = true;
        if (!best || cost < best_cost) {
            best = v;
            best_cost = cost;
        }
    }
    const Joints& q = *best;
    const Config c1 = robot.config_of(q);
    const SingularityDistances d1 = robot.singularity_distances(q);
    out.config = c0;
    out.config_after = c1;
    if (!kept_exists) {
        std::string reachable_as;
        for (const IkSolution& s : all) {
            if (reachable_as.find(letters(s.config)) == std::string::npos) {
                reachable_as += (reachable_as.empty() ? "'" : "', '") + letters(s.config);
            }
        }
        out.status = EditStatus::Unreachable;
        out.reason =
            detail::message("the edited pose is not reachable in the point's configuration '", letters(c0), "' on ",
                            m.name, "; it is reachable as ", reachable_as, "': change the edit or re-teach the point");
        return;
    }
    if (!same_letters(c1)) {
        out.status = EditStatus::ConfigChanged;
        out.reason = detail::message("the solution nearest the original joints has CONFIG '", c1.to_string(),
                                     "', the point's is '", c0.to_string(), "' (", letters_change(c0, c1, q0, q),
                                     "): keeping the configuration needs a larger joint motion; change the edit ",
                                     "or re-teach the point");
        return;
    }
    if (!robot.within_limits(q)) {
        out.status = EditStatus::JointLimit;
        try {
            robot.check_limits(q);
        } catch (const Error& e) {
            out.reason = e.what();
        }
        if (!robot.within_limits(q0)) {
            out.reason += "; the original joints are beyond the model's limits too: check the model's joint range";
        }
        return;
    }
    const bool wrist = d1.wrist_deg < th.wrist_deg && !(d0.wrist_deg < th.wrist_deg);
    const bool shoulder = d1.shoulder_mm < th.shoulder_mm && !(d0.shoulder_mm < th.shoulder_mm);
    const bool elbow = d1.elbow_deg < th.elbow_deg && !(d0.elbow_deg < th.elbow_deg);
    if (wrist || shoulder || elbow) {
        out.status = EditStatus::Singular;
        if (wrist) {
            out.reason = detail::message("wrist singularity: J5 would be ", format_number(d1.wrist_deg),
                                         " deg from aligning J4 and J6 (threshold ", format_number(th.wrist_deg),
                                         " deg; the original is ", format_number(d0.wrist_deg), " deg away)");
        } else if (shoulder) {
            out.reason =
                detail::message("shoulder singularity: the wrist centre would be ", format_number(d1.shoulder_mm),
                                " mm from the J1 axis (threshold ", format_number(th.shoulder_mm),
                                " mm; the original is ", format_number(d0.shoulder_mm), " mm away)");
        } else {
            out.reason = detail::message("elbow singularity: the arm would be ", format_number(d1.elbow_deg),
                                         " deg from fully stretched or folded (threshold ", format_number(th.elbow_deg),
                                         " deg; the original is ", format_number(d0.elbow_deg), " deg away)");
        }
        return;
    }
    out.joints.assign(q.begin(), q.end());
    out.status = EditStatus::Changed;  // final status (Changed / Unchanged) decided when written
}

// ---- the three steps -----------------------------------------------------------------------------

/// Statuses the plan may give a converted point that is left as is.
[[nodiscard]] bool unsolved(EditStatus s) noexcept {
    return s == EditStatus::Unreachable || s == EditStatus::JointLimit || s == EditStatus::Singular ||
           s == EditStatus::ConfigChanged;
}

[[nodiscard]] ErrorCode code_of(EditStatus s) noexcept {
    switch (s) {
        case EditStatus::JointLimit: return ErrorCode::JointLimit;
        case EditStatus::Singular: return ErrorCode::Singular;
        default: return ErrorCode::Unreachable;
    }
}

/// The reason a joint group is left as is when nothing moves it.
[[nodiscard]] std::string left_reason(const JointEditOptions& o, bool robot_group, bool arm_moves, int gp) {
    if (robot_group && arm_moves && !o.robot) {
        return detail::message("a joint point of GP", gp,
                               ", the robot's group: converting it needs the robot model (JointEditOptions::robot)");
    }
    if (robot_group) return "a joint point: the edit does not move the arm and no axis offset applies to it";
    return detail::message("a joint point of GP", gp, ", which is not the robot's group (GP", o.robot_group,
                           "): its joints stay as they are (an axis offset GP", gp, ":J1=... moves them)");
}

/// left_reason, built once per kind (a program may hold many thousand joint points).
class LeftReasons {
public:
    explicit LeftReasons(const JointEditOptions& o) : o_(o) {}
    const std::string& get(bool robot_group, bool arm_moves, int gp) {
        std::string& s = cache_[static_cast<std::size_t>(robot_group) * 2 + static_cast<std::size_t>(arm_moves)]
                               [static_cast<std::size_t>(gp)];
        if (s.empty()) s = left_reason(o_, robot_group, arm_moves, gp);
        return s;
    }

private:
    const JointEditOptions& o_;
    std::array<std::array<std::string, max_motion_groups + 1>, 4> cache_{};
};

/// Step 2 for the joint groups: which are converted, checks before solving, the solutions.
std::vector<PlannedJoint> plan_joints(const Program& program, const EditReport& probe, const JointEditOptions& o,
                                      const ArmEdit& arm, LeftReasons& reasons, std::set<int>& uframes_used,
                                      std::set<int>& utools_used) {
    std::vector<PlannedJoint> plan;
    plan.reserve(probe.count(EditStatus::Joint));
    const bool convert = o.robot.has_value() && static_cast<bool>(arm.apply);
    for_each_entry(program, probe, [&](const Visit& v) {
        if (probe.entries[v.entry].status != EditStatus::Joint) return;
        const PositionGroup& g = program.positions[v.position].groups[v.group];
        PlannedJoint p;
        p.at = v;
        const bool robot_group = g.group == o.robot_group;
        p.converted = robot_group && convert;
        p.left = robot_group && arm.apply && !o.robot;
        plan.push_back(std::move(p));
    });

    // checks that refuse the edit before anything is solved: the arm's points must be what the model
    // describes, and the frames they need must be there
    std::vector<std::string> not_six, rail, missing;
    for (const PlannedJoint& p : plan) {
        if (!p.converted) continue;
        const PositionGroup& g = program.positions[p.at.position].groups[p.at.group];
        const bool all_deg =
            std::all_of(g.joints.begin(), g.joints.end(), [](const AxisValue& a) { return a.unit == AxisUnit::Deg; });
        if (g.joints.size() != 6 || !all_deg) {
            not_six.push_back(detail::message(where(program, p.at), " (", g.joints.size(), " joints",
                                              all_deg ? "" : ", not all in deg", ")"));
        }
        if (!g.extended_axes.empty() && !o.arm_base_fixed) {
            rail.push_back(detail::message(where(program, p.at), " (E1 ", format_number(g.extended_axes[0].value), " ",
                                           unit_name(g.extended_axes[0].unit), ")"));
        }
        const int uf = g.uframe.value_or(0), ut = g.utool.value_or(0);
        for (const auto& [needed, n, used, name] : {std::tuple{arm.needs_uframe, uf, &uframes_used, "UF"},
                                                    std::tuple{arm.needs_utool, ut, &utools_used, "UT"}}) {
            if (!needed || n == 0) continue;
            if (o.frames) {
                used->insert(n);
            } else {
                missing.push_back(detail::message(where(program, p.at), " (", name, " ", n, ")"));
            }
        }
    }
    auto list = [](const std::vector<std::string>& items) {
        std::string s;
        for (std::size_t i = 0; i < items.size() && i < 10; ++i) s += (i ? ", " : "") + items[i];
        if (items.size() > 10) s += detail::message(" and ", items.size() - 10, " more");
        return s;
    };
    if (!not_six.empty()) {
        detail::fail(ErrorCode::SizeMismatch, "the joint points ", list(not_six), " of GP", o.robot_group,
                     " are not the six rotary joints of ", o.robot->name(),
                     ": set robot_group to the arm's group, or leave these points out of the selection");
    }
    if (!rail.empty()) {
        detail::fail(ErrorCode::InvalidArgument, "the joint points ", list(rail), " of GP", o.robot_group,
                     " have extended axes: if they carry the arm (an integrated rail), its base moves with them, ",
                     "which the robot model does not describe; if they do not (a servo gun, an axis beside the arm), ",
                     "set arm_base_fixed; otherwise leave these points out of the selection");
    }
    if (!missing.empty()) {
        detail::fail(ErrorCode::NotFound, "the joint points ", list(missing),
                     " are taught in frames the edit needs but no frame table was given: set "
                     "JointEditOptions::frames with ",
                     arm.needs_uframe ? "UFRAME (base_T_uf)" : "UTOOL (flange_T_tool)", " of each");
    }

    // the solutions
    std::vector<std::string> failed;
    EditStatus first = EditStatus::Changed;
    for (PlannedJoint& p : plan) {
        const PositionGroup& g = program.positions[p.at.position].groups[p.at.group];
        if (!p.converted) {
            if (p.left) p.reason = reasons.get(true, true, g.group);
            continue;
        }
        const Joints q0 = six(values(g.joints));
        const Pose base_T_flange = o.robot->forward(q0);
        const int uf = g.uframe.value_or(0), ut = g.utool.value_or(0);
        const Pose base_T_uf = arm.needs_uframe && uf != 0 ? o.frames->uframe(uf) : Pose{};
        const Pose flange_T_tool = arm.needs_utool && ut != 0 ? o.frames->utool(ut) : Pose{};
        const Pose target = arm.apply(base_T_flange, base_T_uf, flange_T_tool, ut);
        p.before = base_T_flange;
        p.after = target;
        solve(*o.robot, q0, target, o.singularity, p);
        if (unsolved(p.status)) {
            if (failed.empty()) first = p.status;
            failed.push_back(detail::message(where(program, p.at), " (", to_string(p.status), "): ", p.reason));
            p.left = true;
        }
    }
    if (!failed.empty() && !o.skip_unsolved) {
        std::string s;
        for (std::size_t i = 0; i < failed.size() && i < 10; ++i) s += (i ? "; " : "") + failed[i];
        if (failed.size() > 10) s += detail::message("; and ", failed.size() - 10, " more");
        detail::fail(code_of(first), failed.size(), " joint point", failed.size() == 1 ? "" : "s",
                     " cannot be solved after the edit with ", o.robot->name(), ", so nothing was edited: ", s,
                     ". Change the edit, leave these points out of the selection, or set skip_unsolved to keep "
                     "them as they are");
    }
    return plan;
}

/// Step 2 for the axis offsets: each must apply to a selected group, in the file's unit; a joint
/// offset must not leave Cartesian points of its group behind.
void check_axis_offsets(const Program& program, const EditReport& probe, const JointEditOptions& o,
                        const std::vector<PlannedJoint>& plan) {
    std::vector<bool> left(probe.entries.size(), false);
    for (const PlannedJoint& p : plan) left[p.at.entry] = p.left;
    for (const AxisOffset& a : o.axis_offsets) {
        std::size_t selected = 0, with_axis = 0;
        std::optional<std::pair<AxisUnit, std::string>> seen;
        std::string cartesian;
        for_each_entry(program, probe, [&](const Visit& v) {
            const EditStatus s = probe.entries[v.entry].status;
            if (!(edited(s) || s == EditStatus::Joint) || left[v.entry]) return;
            const PositionGroup& g = program.positions[v.position].groups[v.group];
            if (g.group != a.group) return;
            ++selected;
            if (a.kind == AxisOffset::Kind::Joint && g.representation == Representation::Cartesian &&
                cartesian.empty()) {
                cartesian = where(program, v);
            }
            const AxisValue* x = axis_of(g, a);
            if (x == nullptr) return;
            ++with_axis;
            if (a.unit && x->unit != *a.unit) {
                detail::fail(ErrorCode::InvalidArgument, "the axis offset ", to_string(a), " is in ",
                             unit_name(*a.unit), " but ", where(program, v), " writes ", short_axis_name(a), " in ",
                             unit_name(x->unit), ": give the value in ", unit_name(x->unit),
                             " (or no unit, which takes the file's)");
            }
            if (!seen) {
                seen = std::pair{x->unit, where(program, v)};
            } else if (seen->first != x->unit) {
                detail::fail(ErrorCode::InvalidArgument, axis_name(a), " is written in ", unit_name(seen->first),
                             " in ", seen->second, " but in ", unit_name(x->unit), " in ", where(program, v),
                             ": one offset cannot mean both; select the points of one unit (selection numbers)");
            }
        });
        if (!cartesian.empty()) {
            detail::fail(ErrorCode::InvalidArgument, "the axis offset ", to_string(a), " moves a joint of GP", a.group,
                         ", but the selection also holds Cartesian points of GP", a.group, " (", cartesian,
                         "), whose joints it cannot move: select the joint points only, or edit GP", a.group,
                         " as an arm");
        }
        if (with_axis == 0) {
            detail::fail(ErrorCode::NotFound, "the axis offset ", to_string(a), " applies to no point: ",
                         selected == 0 ? detail::message("no selected, taught point has GP", a.group)
                                       : detail::message("none of the ", selected, " selected points of GP", a.group,
                                                         " has ", short_axis_name(a)),
                         "; check the group and the axis (ls info lists them) and the selection");
        }
    }
}

/// Adds the axis offsets of g's group to a copy of its values; `applied[i]` is set for each offset
/// that found its axis.
[[nodiscard]] GroupValues with_axis_offsets(GroupValues nv, const JointEditOptions& o, std::vector<bool>& applied) {
    applied.assign(o.axis_offsets.size(), false);
    for (std::size_t i = 0; i < o.axis_offsets.size(); ++i) {
        const AxisOffset& a = o.axis_offsets[i];
        if (a.group != nv.group) continue;
        if (AxisValue* x = axis_of(nv, a); x != nullptr && !x->untaught) {  // never add to "********"
            x->value += a.offset;
            applied[i] = true;
        }
    }
    return nv;
}

/// Writes `nv` into g unless it prints as g does; returns the status.
EditStatus write(PositionGroup& g, const GroupValues& nv) {
    if (ls_internal::prints_same_as_written(nv, g)) return EditStatus::Unchanged;
    static_cast<GroupValues&>(g) = nv;
    return EditStatus::Changed;
}

/// The three steps: probe, plan, edit (`cartesian` runs the Cartesian edit and returns its report).
JointEditReport edit_with_joints(Program& program, const PointSelection& selection, const JointEditOptions& o,
                                 const ArmEdit& arm, const std::function<EditReport(Program&)>& cartesian) {
    check_options(o);
    LeftReasons reasons(o);
    std::set<int> uframes_used, utools_used;
    std::vector<PlannedJoint> plan;
    const bool probe_needed = !o.axis_offsets.empty() || (o.robot && arm.apply);
    if (probe_needed) {
        const EditReport probe = edit_points(program, selection, [](const CartesianPoint& p) { return p; });
        plan = plan_joints(program, probe, o, arm, reasons, uframes_used, utools_used);
        check_axis_offsets(program, probe, o, plan);
    }

    JointEditReport out;
    static_cast<EditReport&>(out) = cartesian(program);
    out.joints.reserve(out.count(EditStatus::Joint));
    out.axes.resize(o.axis_offsets.size());
    for (std::size_t i = 0; i < o.axis_offsets.size(); ++i) out.axes[i].offset = o.axis_offsets[i];
    std::size_t next = 0;  // the plan lists the Joint entries of the probe, which are those of this report
    std::vector<bool> applied;
    // what is done to one entry; only joint entries, and edited ones when there are axis offsets
    auto visit = [&](const Visit& v) {
        EditEntry& e = out.entries[v.entry];
        PositionGroup& g = program.positions[v.position].groups[v.group];
        if (edited(e.status) && g.representation == Representation::Cartesian) {
            if (o.axis_offsets.empty()) return;
            const GroupValues nv = with_axis_offsets(g, o, applied);
            const EditStatus s = write(g, nv);
            if (s == EditStatus::Changed) e.status = EditStatus::Changed;
            for (std::size_t i = 0; i < applied.size(); ++i) {
                if (!applied[i]) continue;
                if (!out.axes[i].unit) out.axes[i].unit = axis_of(g, o.axis_offsets[i])->unit;
                if (s == EditStatus::Changed) {
                    ++out.axes[i].moved;
                    out.axes[i].points.push_back(e.point);
                }
            }
            return;
        }
        if (e.status != EditStatus::Joint) return;
        PlannedJoint p;
        if (probe_needed) {
            if (next >= plan.size() || plan[next].at.entry != v.entry) {
                detail::fail(ErrorCode::InvalidArgument, "internal: the edit passed on ", where(program, v),
                             " as a joint point, which the probe did not");
            }
            p = std::move(plan[next++]);
        } else {
            p.at = v;
            p.left = g.group == o.robot_group && arm.apply && !o.robot;
        }
        JointEditEntry j;
        j.point = e.point;
        j.group = e.group;
        j.joints_before = values(g.joints);
        j.extended_axes_before = values(g.extended_axes);
        if (p.before) j.base_T_flange_before = p.before->xyzwpr();
        if (p.after) j.base_T_flange_after = p.after->xyzwpr();
        j.config = p.config;
        if (!p.left) j.config_after = p.config_after;
        if (p.left) {
            e.status = p.status;
            e.reason = p.reason.empty() ? reasons.get(g.group == o.robot_group, true, g.group) : p.reason;
        } else {
            GroupValues nv = g;
            for (std::size_t k = 0; k < p.joints.size(); ++k) nv.joints[k].value = p.joints[k];
            nv = with_axis_offsets(std::move(nv), o, applied);
            const bool any_applied = std::find(applied.begin(), applied.end(), true) != applied.end();
            if (!p.converted && !any_applied) {
                e.reason = reasons.get(g.group == o.robot_group, static_cast<bool>(arm.apply), g.group);
            } else {
                e.status = write(g, nv);
                e.reason.clear();
                for (std::size_t i = 0; i < applied.size(); ++i) {
                    if (!applied[i]) continue;
                    if (!out.axes[i].unit) out.axes[i].unit = axis_of(g, o.axis_offsets[i])->unit;
                    if (e.status == EditStatus::Changed) {
                        ++out.axes[i].moved;
                        out.axes[i].points.push_back(e.point);
                    }
                }
            }
        }
        j.status = e.status;
        j.reason = e.reason;
        j.joints_after = values(g.joints);
        j.extended_axes_after = values(g.extended_axes);
        out.joints.push_back(std::move(j));
    };
    for_each_entry(program, out, [&](const Visit& v) {
        // most entries need nothing (a Cartesian point the edit made, no axis offsets): decided from
        // the status alone, without the group
        const EditStatus s = out.entries[v.entry].status;
        if (s == EditStatus::Joint || (edited(s) && !o.axis_offsets.empty())) visit(v);
    });
    out.uframes_used.assign(uframes_used.begin(), uframes_used.end());
    out.utools_used.assign(utools_used.begin(), utools_used.end());
    return out;
}

}  // namespace

// ---- public ------------------------------------------------------------------------------------------

AxisOffset parse_axis_offset(std::string_view text) {
    const std::string original(text);
    auto bad = [&](std::string_view why) -> Error {
        return Error(ErrorCode::InvalidArgument,
                     detail::message("the axis offset '", original, "' ", why, ": ", axis_offset_form));
    };
    using ls_internal::trim;
    std::string_view s = trim(text);
    AxisOffset a;
    if (const auto colon = s.find(':'); colon != std::string_view::npos) {
        const std::string_view gp = trim(s.substr(0, colon));
        const auto n = gp.size() > 2 && ls_internal::upper(gp[0]) == 'G' && ls_internal::upper(gp[1]) == 'P'
                           ? ls_internal::parse_uint(gp.substr(2))
                           : std::nullopt;
        if (!n || *n < 1 || *n > max_motion_groups) {
            throw bad(detail::message("names the group '", gp, "', not GP1..GP", max_motion_groups));
        }
        a.group = *n;
        s = trim(s.substr(colon + 1));
    }
    const auto eq = s.find('=');
    if (eq == std::string_view::npos) throw bad("has no '='");
    const std::string_view axis = trim(s.substr(0, eq));
    std::string_view value = trim(s.substr(eq + 1));
    const auto index = axis.size() >= 2 ? ls_internal::parse_uint(axis.substr(1)) : std::nullopt;
    const char letter = axis.empty() ? '\0' : ls_internal::upper(axis[0]);
    if ((letter != 'E' && letter != 'J') || !index) throw bad(detail::message("names the axis '", axis, "'"));
    a.kind = letter == 'E' ? AxisOffset::Kind::Extended : AxisOffset::Kind::Joint;
    const int top = a.kind == AxisOffset::Kind::Extended ? 3 : static_cast<int>(max_joints);
    if (*index < 1 || *index > top) {
        throw bad(detail::message("names ", letter, *index, ", but ",
                                  letter == 'E' ? "extended axes are E1..E3" : "joints are J1..J9"));
    }
    a.index = *index;
    auto ends_with = [](std::string_view v, std::string_view suffix) {
        return v.size() >= suffix.size() && ls_internal::iequals(v.substr(v.size() - suffix.size()), suffix);
    };
    if (ends_with(value, "mm")) {
        a.unit = AxisUnit::Mm;
        value = trim(value.substr(0, value.size() - 2));
    } else if (ends_with(value, "deg")) {
        a.unit = AxisUnit::Deg;
        value = trim(value.substr(0, value.size() - 3));
    }
    if (!value.empty() && value.front() == '+') value.remove_prefix(1);
    double v = 0.0;
    if (value.empty() || value.front() == '+' || !ls_internal::parse_number(value, v)) {
        throw bad(detail::message("has the value '", value, "', which is not a decimal number (e.g. +100, -2.5)"));
    }
    a.offset = v;
    return a;
}

std::string to_string(const AxisOffset& a) {
    return axis_name(a) + "=" + (a.offset >= 0.0 ? "+" : "") + format_number(a.offset) +
           (a.unit ? std::string(unit_name(*a.unit)) : std::string());
}

std::size_t JointEditReport::count_joints(EditStatus status) const noexcept {
    return static_cast<std::size_t>(
        std::count_if(joints.begin(), joints.end(), [&](const JointEditEntry& e) { return e.status == status; }));
}

JointEditReport shift(Program& program, const Pose& offset, const PointSelection& selection,
                      const JointEditOptions& options) {
    ArmEdit arm;
    if (!is_identity(offset)) {
        arm.needs_uframe = true;
        arm.apply = [&](const Pose& base_T_flange, const Pose& base_T_uf, const Pose&, int) {
            return base_T_uf * offset * base_T_uf.inverse() * base_T_flange;
        };
    }
    return edit_with_joints(program, selection, options, arm, [&](Program& p) { return shift(p, offset, selection); });
}

JointEditReport tool_shift(Program& program, const Pose& right, const PointSelection& selection,
                           const JointEditOptions& options) {
    ArmEdit arm;
    if (!is_identity(right)) {
        arm.needs_utool = true;
        arm.apply = [&](const Pose& base_T_flange, const Pose&, const Pose& flange_T_tool, int) {
            return base_T_flange * flange_T_tool * right * flange_T_tool.inverse();
        };
    }
    return edit_with_joints(program, selection, options, arm,
                            [&](Program& p) { return tool_shift(p, right, selection); });
}

CellTransferJointEdit transfer(Program& program, const FrameTable& frames_a, const Pose& baseB_T_baseA,
                               TransferMode mode, ToolTransfer tools, std::span<const RobotTool> robot_b_tools,
                               const PointSelection& selection, const JointEditOptions& options) {
    // robot B's tools checked (duplicates, numbers) before anything, as transfer does
    (void)transfer_points({}, frames_a, baseB_T_baseA, mode, tools, robot_b_tools);
    ArmEdit arm;
    if (!is_identity(baseB_T_baseA) || !robot_b_tools.empty()) {
        arm.apply = [&](const Pose& base_T_flange, const Pose&, const Pose&, int ut) {
            Pose tool_a_T_tool_b;  // UT_A · (UT_B)⁻¹ for a tool of robot B that differs
            for (const RobotTool& t : robot_b_tools) {
                if (t.utool == ut) tool_a_T_tool_b = frames_a.utool(ut) * t.flange_T_tool.inverse();
            }
            return baseB_T_baseA * base_T_flange * tool_a_T_tool_b;
        };
    }
    CellTransferJointEdit out;
    out.report = edit_with_joints(program, selection, options, arm, [&](Program& p) {
        CellTransferEdit t = transfer(p, frames_a, baseB_T_baseA, mode, tools, robot_b_tools, selection);
        out.frames_b = std::move(t.frames_b);
        out.uframe_offsets = std::move(t.uframe_offsets);
        return std::move(t.report);
    });
    return out;
}

}  // namespace cellframe::fanuc
