// The robot model and the axis options of `ls shift`, `ls tool-shift` and `ls transfer` (see
// ls_robot.hpp; docs/cli.md, "Joint points and extended axes").

#include "ls_robot.hpp"

#include <cellframe/core/error.hpp>
#include <cellframe/core/format.hpp>
#include <cellframe/kinematics/robot.hpp>
#include <cellframe/kinematics/robots.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

#include "common.hpp"
#include "ls_common.hpp"
#include "robot_model.hpp"

namespace cellframe::cli {

using fanuc::EditStatus;
using fanuc::JointEditEntry;
using fanuc::JointEditReport;

namespace {

// ---- checks after the edit --------------------------------------------------------------------------

bool unsolved(EditStatus s) {
    return s == EditStatus::Unreachable || s == EditStatus::JointLimit || s == EditStatus::Singular ||
           s == EditStatus::ConfigChanged;
}

/// Refuses (Error, exit 2) when joint points could not be solved and --skip-unsolved was not given.
void refuse_unsolved(const fanuc::Program& prog, const JointEditReport& r, const RobotSetup& s) {
    if (s.skip_unsolved) return;
    std::ostringstream os;
    std::size_t n = 0;
    std::optional<ErrorCode> code;
    for (const JointEditEntry& e : r.joints) {
        if (!unsolved(e.status)) continue;
        if (!code) {
            code = e.status == EditStatus::JointLimit ? ErrorCode::JointLimit
                   : e.status == EditStatus::Singular ? ErrorCode::Singular
                                                      : ErrorCode::Unreachable;
        }
        if (n++ < 10)
            os << (n > 1 ? "; " : "") << point_name(prog, e.point) << " GP" << e.group << " ("
               << fanuc::to_string(e.status) << "): " << e.reason;
    }
    if (n == 0) return;
    if (n > 10) os << "; and " << n - 10 << " more";
    fail(*code, n, " joint point", n == 1 ? "" : "s", " cannot be solved after the edit with ", s.options.robot->name(),
         ", nothing was written: ", os.str(),
         ". Change the edit, leave these points out (--points), or pass --skip-unsolved to keep them as they are");
}

/// Refuses (UsageError) joint points converted in a UF whose value was not given.
void refuse_missing_uframes(const fanuc::Program& prog, const JointEditReport& r, const RobotSetup& s) {
    std::map<int, std::vector<int>> missing;
    for (int uf : r.uframes_used) {
        if (s.uframes_given.count(uf) == 0) missing[uf];
    }
    if (missing.empty()) return;
    const PositionIndex index(prog);  // a lookup per converted point: no scan of the program each
    for (const JointEditEntry& e : r.joints) {
        if (!e.base_T_flange_before) continue;  // not converted
        const auto* g = index.find(e.point)->group(e.group);
        const auto it = missing.find(g->uframe.value_or(0));
        if (it != missing.end()) it->second.push_back(e.point);
    }
    std::ostringstream os;
    os << "--robot converts each joint point in its user frame, whose value the program does not hold: ";
    bool first = true;
    for (const auto& [uf, pts] : missing) {
        os << (first ? "" : ", ") << "UF " << uf << " (" << point_name(prog, pts.front())
           << (pts.size() > 1 ? " and others" : "") << ")";
        first = false;
    }
    const int n = missing.begin()->first;
    os << (missing.size() == 1 ? " needs" : " need") << " --uframe-value " << n << "=X,Y,Z,W,P,R (UFRAME[" << n
       << "] in R)" << (missing.size() == 1 ? "" : " and the same for each of the others");
    if (missing.size() == 1) os << ", or --old-frame with --uframe " << n;
    throw UsageError(os.str());
}

/// The reasons of joint points left as is, in the command's words (the library names its options).
void cli_reasons(JointEditReport& r, const RobotSetup& s) {
    if (s.options.robot) return;
    const std::string reason = "a joint point: converting it needs the robot model (--robot NAME|FILE.json)";
    auto library_words = [](const std::string& why) {
        return why.find("JointEditOptions::robot") != std::string::npos;
    };
    for (auto& e : r.entries) {
        if (e.status == EditStatus::Joint && library_words(e.reason)) e.reason = reason;
    }
    for (auto& e : r.joints) {
        if (e.status == EditStatus::Joint && library_words(e.reason)) e.reason = reason;
    }
}

std::string joints_text(const std::vector<double>& q, const char* prefix) {
    std::string s;
    for (std::size_t i = 0; i < q.size(); ++i)
        s += std::string(i ? "  " : "") + prefix + std::to_string(i + 1) + " " + num_w(q[i], 9);
    return s;
}

std::string status_text(EditStatus s) {
    switch (s) {
        case EditStatus::Changed: return "changed";
        case EditStatus::Unchanged: return "unchanged";
        case EditStatus::Unreachable: return "left as is (unreachable)";
        case EditStatus::JointLimit: return "left as is (joint limit)";
        case EditStatus::Singular: return "left as is (singular)";
        case EditStatus::ConfigChanged: return "left as is (configuration change)";
        default: return "left as is";
    }
}

}  // namespace

// ---- options ------------------------------------------------------------------------------------------

void add_robot_options(CLI::App& sub, RobotOptions& o, RobotEditKind kind) {
    o.kind = kind;
    sub.add_option("--robot", o.robot,
                   "Convert the joint points of the robot's group through this kinematic model: a preset (" +
                       robot_preset_names() +
                       ") or a model file FILE.json. Each joint point gets the same edit as the Cartesian points "
                       "(its pose in its UF and UT) and is solved back in its configuration, nearest the original "
                       "joints; points that cannot be solved refuse the edit (see --skip-unsolved). E.g. --robot "
                       "lrmate200id "
                       "--uframe-value 1=400,0,0,0,0,0")
        ->type_name("NAME|FILE");
    sub.add_option("--robot-group", o.robot_group, "The motion group the robot model drives (default 1)")
        ->type_name("GP")
        ->check(CLI::Range(1, fanuc::max_motion_groups));
    sub.add_option("--axis-offset", o.axis_offsets,
                   "Add VALUE to an extended axis (E1..E3) or a joint of another group (J1..J9) of every selected "
                   "point that has it, in the axis's unit (mm or deg as the file says); GP1 unless GPk: is given; "
                   "repeatable, e.g. --axis-offset E1=+100 --axis-offset GP2:J1=-90deg")
        ->type_name("[GPk:]AXIS=VALUE");
    if (kind == RobotEditKind::Shift) {
        sub.add_option("--uframe-value", o.uframe_values,
                       "UFRAME[N] in R, N=X,Y,Z,W,P,R: needed with --robot for joint points taught in UF N (the "
                       "offset is applied in their UF); repeatable")
            ->type_name("N=X,Y,Z,W,P,R");
    }
    sub.add_flag("--skip-unsolved", o.skip_unsolved,
                 "With --robot: leave joint points that would become unreachable, singular, beyond a joint limit or "
                 "change configuration as they are (listed in the report) instead of refusing the edit");
    sub.add_flag("--arm-base-fixed", o.arm_base_fixed,
                 "With --robot: the extended axes of the robot's group do not carry the arm (no integrated rail), so "
                 "joint points with E1..E3 can be converted");
}

RobotSetup prepare_robot(const RobotOptions& o) {
    RobotSetup s;
    if (!o.robot.empty()) s.options.robot = load_robot(o.robot);
    s.options.robot_group = o.robot_group;
    s.options.arm_base_fixed = o.arm_base_fixed;
    s.options.skip_unsolved = true;  // refused here, after the frames are checked (refuse_unsolved)
    s.skip_unsolved = o.skip_unsolved;
    if (!s.options.robot && (o.skip_unsolved || o.arm_base_fixed || !o.uframe_values.empty())) {
        throw UsageError(
            "--skip-unsolved, --arm-base-fixed and --uframe-value are for joint points converted with --robot: give "
            "--robot NAME|FILE.json");
    }
    for (const auto& text : o.axis_offsets) {
        try {
            s.options.axis_offsets.push_back(fanuc::parse_axis_offset(text));
        } catch (const Error& e) {
            throw UsageError(std::string("--axis-offset: ") + e.what());
        }
    }
    FrameTable frames;
    for (const auto& text : o.uframe_values) {
        const auto [n, pose] = parse_numbered_pose_option(text, "--uframe-value", 1, max_uframe);
        if (!s.uframes_given.insert(n).second) throw UsageError(message("--uframe-value gives UF ", n, " twice"));
        frames.set_uframe(n, pose);
    }
    s.options.frames = frames;
    return s;
}

// ---- edits ------------------------------------------------------------------------------------------------

JointEditReport robot_shift(fanuc::Program& prog, const Pose& offset, const fanuc::PointSelection& sel, RobotSetup s,
                            const std::string& old_frame) {
    if (!old_frame.empty() && sel.uframe && *sel.uframe != 0 && s.uframes_given.count(*sel.uframe) == 0) {
        // --old-frame is UFRAME[N] before the move: the value joint points of UF N need
        s.options.frames->set_uframe(*sel.uframe, parse_xyzwpr_option(old_frame, "--old-frame"));
        s.uframes_given.insert(*sel.uframe);
    }
    JointEditReport r = fanuc::shift(prog, offset, sel, s.options);
    cli_reasons(r, s);
    refuse_missing_uframes(prog, r, s);
    refuse_unsolved(prog, r, s);
    return r;
}

JointEditReport robot_tool_shift(fanuc::Program& prog, const Pose& right, const fanuc::PointSelection& sel,
                                 RobotSetup s, const Pose& old_tool) {
    // the points were taught with --old-tool, whatever their UT number (as for the Cartesian points)
    for (int k = 1; k <= max_utool; ++k) s.options.frames->set_utool(k, old_tool);
    JointEditReport r = fanuc::tool_shift(prog, right, sel, s.options);
    cli_reasons(r, s);
    refuse_unsolved(prog, r, s);
    return r;
}

fanuc::CellTransferJointEdit robot_transfer(fanuc::Program& prog, const FrameTable& frames_a, const Pose& baseB_T_baseA,
                                            std::span<const RobotTool> robot_b_tools, const fanuc::PointSelection& sel,
                                            RobotSetup s) {
    fanuc::CellTransferJointEdit t = fanuc::transfer(prog, frames_a, baseB_T_baseA, TransferMode::ShiftPoints,
                                                     ToolTransfer::KeepToolValues, robot_b_tools, sel, s.options);
    cli_reasons(t.report, s);
    refuse_unsolved(prog, t.report, s);
    return t;
}

// ---- reports ----------------------------------------------------------------------------------------------

void print_robot_report(const fanuc::Program& prog, const JointEditReport& r, const RobotSetup& s, bool brief) {
    if (!s.active()) return;
    const auto& o = s.options;
    if (o.robot) {
        std::size_t converted = 0;
        for (const JointEditEntry& e : r.joints) converted += e.base_T_flange_before ? 1 : 0;
        std::cout << "Joint points of GP" << o.robot_group << " through " << printable(o.robot->name()) << ": "
                  << converted
                  << " converted (the same edit in each point's UF and UT, solved in its configuration nearest the "
                     "original joints)";
        std::size_t left = 0;
        for (const JointEditEntry& e : r.joints) left += unsolved(e.status) ? 1 : 0;
        if (left > 0) std::cout << ", " << left << " left as is (--skip-unsolved)";
        std::cout << "\n";
        if (!brief) {
            const PositionIndex index(prog);  // a name per converted point: no scan of the program each
            for (const JointEditEntry& e : r.joints) {
                if (!e.base_T_flange_before) continue;
                std::cout << "  " << pad(point_name(index, e.point), 18) << " GP" << e.group << "  "
                          << status_text(e.status);
                if (e.config) std::cout << "  CONFIG '" << e.config->to_string() << "'";
                if (e.config_after && e.config && e.config_after->turns != e.config->turns) {
                    std::cout << " -> '" << e.config_after->to_string() << "' (a joint passed +-180 deg)";
                }
                if (unsolved(e.status)) std::cout << ": " << printable(e.reason);
                std::cout << "\n      before  " << joints_text(e.joints_before, "J") << "\n";
                if (e.status == EditStatus::Changed)
                    std::cout << "      after   " << joints_text(e.joints_after, "J") << "\n";
            }
        }
    }
    for (const fanuc::AxisOffsetResult& a : r.axes) {
        fanuc::AxisOffset plain = a.offset;  // the unit once, the file's
        plain.unit.reset();
        const auto unit = a.unit ? a.unit : a.offset.unit;
        std::cout << "Axis offset " << fanuc::to_string(plain) << (unit ? " " + unit_text(*unit) : "") << ": "
                  << a.moved << " point" << (a.moved == 1 ? "" : "s") << " moved";
        if (!a.points.empty() && !brief) {
            std::cout << " (";
            for (std::size_t i = 0; i < a.points.size() && i < 20; ++i) {
                std::cout << (i ? ", " : "") << "P[" << a.points[i] << "]";
            }
            if (a.points.size() > 20) std::cout << ", ...";
            std::cout << ")";
        }
        std::cout << "\n";
    }
}

json robot_json(const JointEditReport& r, const RobotSetup& s, bool joint_points) {
    json robot = nullptr;
    if (s.options.robot) robot = {{"name", s.options.robot->name()}, {"group", s.options.robot_group}};
    json joints = joint_points ? json::array() : json(nullptr);
    if (joint_points) {
        for (const JointEditEntry& e : r.joints) joints.push_back(to_json(e));
    }
    json axes = json::array();
    for (const fanuc::AxisOffsetResult& a : r.axes) axes.push_back(to_json(a));
    return {{"robot", robot}, {"joint_points", joints}, {"axis_offsets", axes}};
}

}  // namespace cellframe::cli
