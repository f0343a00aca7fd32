// `cellframe ls transfer --calibration-a A.json --calibration-b B.json` (see ls_transfer_robot.hpp;
// docs/cli.md, "Robot A to robot B"): each point of calibrated robot A converted for calibrated
// robot B one at a time through the calibration layer (cellframe::transfer_to_robot,
// transfer_joints_to_robot: the functions fanuc::transfer_to_robot applies to a whole program), so
// that a point robot B cannot reach is reported by name instead of ending the whole transfer.

#include "ls_transfer_robot.hpp"

#include <cellframe/calibration/calibration.hpp>
#include <cellframe/calibration/compensation.hpp>
#include <cellframe/calibration/robot_transfer.hpp>
#include <cellframe/core/error.hpp>
#include <cellframe/core/format.hpp>
#include <cellframe/core/pose.hpp>
#include <cellframe/frames/point.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "calibration_file.hpp"
#include "json.hpp"
#include "ls_common.hpp"
#include "robot_model.hpp"

namespace cellframe::cli {

namespace {

using fanuc::EditStatus;

/// The robot model of the transfer: --robot, or the preset whose name the calibration file of
/// robot A gives (a file `cellframe calibrate --robot PRESET` wrote).
Robot transfer_robot(const CalibratedTransferInput& in) {
    if (!in.robot.empty()) return load_robot(in.robot);
    std::ifstream f(in.calibration_a, std::ios::binary);
    if (!f) {
        fail(ErrorCode::IoError, "--calibration-a ", in.calibration_a,
             ": cannot open the file for reading: check the path");
    }
    std::ostringstream text;
    text << f.rdbuf();
    const json j = json::parse(text.str(), nullptr, false);
    const std::string name =
        j.is_object() && j.contains("robot") && j["robot"].is_string() ? j["robot"].get<std::string>() : "";
    for (const RobotPreset& p : robot_presets()) {
        const Robot r = p.make();
        if (!name.empty() && r.name() == name) return r;
    }
    if (name.empty()) return load_robot(robot_presets().front().name);  // read_calibration names the bad field
    throw UsageError(message("--calibration-a ", in.calibration_a, " is the calibration of a ", printable(name),
                             ", which is no preset (", robot_preset_names(),
                             "): give its model file, --robot FILE.json"));
}

/// What became of one point the transfer visited.
struct Visit {
    int point = 0, group = 1;
    bool joint = false;
    std::optional<CompensatedPoint> result;  ///< robot B's solution (none: not solved)
    EditStatus status = EditStatus::Changed;
    std::string reason;
};

/// The status of a point robot B cannot take, from the library's error.
std::optional<EditStatus> unsolved_status(ErrorCode c) {
    switch (c) {
        case ErrorCode::Unreachable:
        case ErrorCode::NotConverged: return EditStatus::Unreachable;
        case ErrorCode::JointLimit: return EditStatus::JointLimit;
        case ErrorCode::Singular: return EditStatus::Singular;
        default: return std::nullopt;
    }
}

ErrorCode code_of(EditStatus s) {
    return s == EditStatus::JointLimit ? ErrorCode::JointLimit
           : s == EditStatus::Singular ? ErrorCode::Singular
                                       : ErrorCode::Unreachable;
}

bool unsolved(const Visit& v) { return !v.result; }

/// The points edit_points will visit, in its order: a pass over a copy with edits that change
/// nothing (what it visits is what it reports Unchanged). Refuses (UsageError) Cartesian points
/// whose UT is not given with --tool-a: the written values are for robot B's controller, which
/// applies UTOOL[k] (robot A's value, kept), so the transfer needs it.
std::vector<Visit> visits_of(const fanuc::Program& prog, const CalibratedTransferInput& in) {
    fanuc::Program probe = prog;
    std::map<int, int> missing_ut;  // UT -> first point
    std::vector<bool> joint;
    const fanuc::EditReport r = fanuc::edit_points(
        probe, in.selection,
        [&](const CartesianPoint& p) {
            joint.push_back(false);
            if (p.utool != 0 && in.utools_given.count(p.utool) == 0) missing_ut.emplace(p.utool, 0);
            return p;
        },
        [&](const JointPoint& p) {
            joint.push_back(true);
            return p;
        });
    std::vector<Visit> out;
    for (const auto& e : r.entries) {
        if (e.status != EditStatus::Unchanged && e.status != EditStatus::Changed) continue;
        Visit v;
        v.point = e.point;
        v.group = e.group;
        v.joint = joint.at(out.size());
        if (!v.joint) {
            const auto* g = prog.find_position(e.point)->group(e.group);
            auto it = missing_ut.find(g->utool.value_or(0));
            if (it != missing_ut.end() && it->second == 0) it->second = e.point;
        }
        out.push_back(std::move(v));
    }
    if (!missing_ut.empty()) {
        std::ostringstream os;
        os << "the program's Cartesian points use ";
        bool first = true;
        for (const auto& [ut, point] : missing_ut) {
            os << (first ? "" : ", ") << "UT " << ut << " (" << point_name(prog, point) << ")";
            first = false;
        }
        os << " whose value is not given: robot B's controller applies UTOOL[k] (robot A's value) to the written "
              "points, so pass --tool-a N=X,Y,Z,W,P,R for each";
        throw UsageError(os.str());
    }
    return out;
}

std::string joints_text(const std::array<double, 6>& q) {
    std::string s;
    for (std::size_t i = 0; i < 6; ++i) s += std::string(i ? "  " : "") + "J" + std::to_string(i + 1) + num_w(q[i], 10);
    return s;
}

json visit_json(const Visit& v, const fanuc::Program& prog) {
    json j = {{"point", v.point},
              {"name", utf8(point_name(prog, v.point))},
              {"group", v.group},
              {"representation", v.joint ? "joint" : "cartesian"},
              {"status", std::string(fanuc::to_string(v.status))}};
    if (!v.result) {
        j["reason"] = v.reason;
        j["joints_b_deg"] = nullptr;
        return j;
    }
    const CompensatedPoint& c = *v.result;
    j["joints_b_deg"] = json(std::vector<double>(c.joints_deg.begin(), c.joints_deg.end()));
    j["config_b"] = c.config.to_string();
    j["within_limits"] = c.within_limits;
    j["residual_mm"] = c.residual_mm;
    j["residual_deg"] = c.residual_deg;
    j["correction_mm"] = c.correction_mm;
    j["correction_deg"] = c.correction_deg;
    j["iterations"] = c.iterations;
    return j;
}

}  // namespace

void run_calibrated_transfer(fanuc::Program& prog, const CalibratedTransferInput& in, const std::filesystem::path& out,
                             const OutputOptions& o) {
    const Robot robot = transfer_robot(in);
    const CalibratedRobot a{robot, read_calibration(in.calibration_a, robot, "--calibration-a")};
    const CalibratedRobot b{robot, read_calibration(in.calibration_b, robot, "--calibration-b")};
    const Pose& baseB_T_baseA = in.alignment.baseB_T_baseA;

    std::vector<Visit> visits = visits_of(prog, in);
    RobotTransferOptions options;
    options.mode = TransferMode::ShiftPoints;
    options.tools = ToolTransfer::KeepToolValues;  // robot B's UTOOL keep robot A's values, as the cell transfer
    options.robot_b_tools = in.tools_b;
    // cell B's frame table (this also refuses a tool of robot B listed twice before any point is edited)
    const FrameTable frames_b =
        transfer_points({}, in.frames_a, baseB_T_baseA, options.mode, options.tools, in.tools_b).frames;
    auto tool_b_of = [&](int ut) {
        for (const RobotTool& t : in.tools_b) {
            if (t.utool == ut) return t.flange_T_tool;
        }
        return in.frames_a.utool(ut);
    };

    std::size_t k = 0;
    auto record_failure = [&](Visit& v, const Error& e) {
        const std::optional<EditStatus> s = unsolved_status(e.code());
        if (!s) throw;
        v.status = *s;
        v.reason = e.what();
        // the library numbers the point within the one-point list it was given: the report names it
        for (const char* prefix : {"point 1: ", "joint point 1: "}) {
            if (v.reason.rfind(prefix, 0) == 0) v.reason.erase(0, std::string(prefix).size());
        }
    };
    fanuc::EditReport report = fanuc::edit_points(
        prog, in.selection,
        [&](const CartesianPoint& p) {
            Visit& v = visits.at(k++);
            try {
                const CartesianPoint one[1] = {p};
                RobotTransfer t = cellframe::transfer_to_robot(a, b, one, in.frames_a, baseB_T_baseA, options);
                const CompensatedPoint& c = t.compensation.front();
                if (!c.within_limits) {
                    v.status = EditStatus::JointLimit;
                    v.reason = "robot B's joints " + joints_text(c.joints_deg) + " are beyond its joint limits";
                    return p;
                }
                v.result = c;
                return t.points.front();
            } catch (const Error& e) {
                record_failure(v, e);
                return p;
            }
        },
        [&](const JointPoint& jp) {
            Visit& v = visits.at(k++);
            const auto* g = prog.find_position(v.point)->group(v.group);
            const int ut = g->utool.value_or(0);
            if (jp.joints.size() != 6) {
                fail(ErrorCode::InvalidArgument, point_name(prog, v.point), " GP", v.group, " has ", jp.joints.size(),
                     " joints: a calibration is of a 6-axis arm; leave the point out (--points) or select the "
                     "arm's group (--group)");
            }
            std::array<double, 6> q{};
            std::copy(jp.joints.begin(), jp.joints.end(), q.begin());
            try {
                const std::array<double, 6> qs[1] = {q};
                const CompensatedPoint c =
                    cellframe::transfer_joints_to_robot(a, b, qs, baseB_T_baseA, in.frames_a.utool(ut), tool_b_of(ut))
                        .front();
                if (!c.within_limits) {
                    v.status = EditStatus::JointLimit;
                    v.reason = "robot B's joints " + joints_text(c.joints_deg) + " are beyond its joint limits";
                    return jp;
                }
                v.result = c;
                return JointPoint{{c.joints_deg.begin(), c.joints_deg.end()}, jp.extended_axes, jp.comment};
            } catch (const Error& e) {
                record_failure(v, e);
                return jp;
            }
        });

    // the report says why each unsolved point was left as it was
    {
        std::size_t i = 0;
        for (auto& e : report.entries) {
            if (e.status != EditStatus::Unchanged && e.status != EditStatus::Changed) continue;
            Visit& v = visits.at(i++);
            if (v.result) {
                v.status = e.status;
            } else {
                e.status = v.status;
                e.reason = v.reason;
                e.after.reset();
            }
        }
    }
    std::size_t failed = 0;
    std::ostringstream why;
    std::optional<ErrorCode> first_code;
    for (const Visit& v : visits) {
        if (!unsolved(v)) continue;
        if (!first_code) first_code = code_of(v.status);
        if (failed++ < 10) {
            why << (failed > 1 ? "; " : "") << point_name(prog, v.point) << " GP" << v.group << " ("
                << fanuc::to_string(v.status) << "): " << v.reason;
        }
    }
    if (failed > 10) why << "; and " << failed - 10 << " more";
    if (failed > 0 && !in.skip_unsolved) {
        fail(*first_code, failed, " point", failed == 1 ? "" : "s", " cannot be transferred to robot B, nothing was ",
             "written: ", why.str(),
             ". Check the alignment and the calibration files, leave these points out (--points), or pass "
             "--skip-unsolved to write the others and keep these as they are (listed in the report)");
    }
    std::vector<fanuc::UframeOffset> offsets;
    {
        std::set<int> ufs;
        for (const Visit& v : visits) {
            if (!v.result || v.joint) continue;
            ufs.insert(prog.find_position(v.point)->group(v.group)->uframe.value_or(0));
        }
        for (int uf : ufs) offsets.push_back({uf, cell_frame_offset(in.frames_a.uframe(uf), baseB_T_baseA)});
    }
    const std::string written = finish_output(prog, out, o);
    const MotionsNotEdited not_edited = motions_not_edited(prog);

    if (in.json) {
        json head = {{"command", "ls transfer"},
                     {"input", in.file},
                     {"output", output_json(out, o)},
                     {"calibration_a", in.calibration_a},
                     {"calibration_b", in.calibration_b},
                     {"robot", utf8(robot.name())},
                     {"alignment", alignment_json(in.alignment)}};
        json ufj = json::object();
        for (const auto& u : offsets) ufj[std::to_string(u.uframe)] = to_json(u.offset);
        head["uframe_offsets"] = ufj;
        json pts = json::array();
        for (const Visit& v : visits) pts.push_back(visit_json(v, prog));
        head["robot_b_points"] = pts;
        head["motions_not_edited"] = to_json(not_edited);
        print_json(merge(head, to_json(report, prog)));
        note_motions_not_edited(not_edited, "transferred");
        return;
    }
    std::cout << "Transfer " << printable(prog.name) << " (" << printable(in.file) << ") from robot A ("
              << printable(in.calibration_a) << ") to robot B (" << printable(in.calibration_b) << "), both "
              << printable(robot.name())
              << ": each point as robot A really reaches it (A's identified model), carried into robot B's base "
                 "(Eq. 22-24) and compensated for B's identified model\n";
    std::cout << "  alignment: " << in.alignment.method << "\n";
    print_alignment_fits(std::cout, in.alignment);
    std::cout << "  base_B_T_base_A  " << xyzwpr_text(baseB_T_baseA.xyzwpr()) << "\n";
    const Xyzwpr x = baseB_T_baseA.xyzwpr();
    const bool moved = x.x != 0.0 || x.y != 0.0 || x.z != 0.0 || x.w != 0.0 || x.p != 0.0 || x.r != 0.0;
    for (const auto& u : moved ? offsets : std::vector<fanuc::UframeOffset>{}) {
        std::cout << "  UF " << u.uframe << " keeps its values on robot B (before compensation its points move by Oc = "
                  << xyzwpr_text(u.offset.xyzwpr()) << ")\n";
    }
    if (!in.tools_b.empty()) {
        std::cout << "  robot B's tools differ: points absorb UT_B^-1 * UT_A (UTOOL keeps robot A's values)\n";
    }
    (void)frames_b;
    print_report(prog, report, in.brief);
    std::size_t solved = 0;
    double worst_mm = 0.0, worst_deg = 0.0;
    for (const Visit& v : visits) {
        if (!v.result) continue;
        ++solved;
        worst_mm = std::max(worst_mm, v.result->correction_mm);
        worst_deg = std::max(worst_deg, v.result->correction_deg);
    }
    std::cout << "Robot B: " << solved << " point" << (solved == 1 ? "" : "s") << " solved on its identified model";
    if (failed > 0) std::cout << ", " << failed << " left as they were (--skip-unsolved)";
    if (solved > 0) {
        std::cout << "; largest compensation " << format_number(worst_mm, 3) << " mm, " << format_number(worst_deg, 4)
                  << " deg";
    }
    std::cout << "\n";
    if (!in.brief) {
        for (const Visit& v : visits) {
            std::cout << "  " << pad(point_name(prog, v.point), 18) << " GP" << v.group << "  ";
            if (v.result) {
                std::cout << joints_text(v.result->joints_deg) << "  CONFIG '" << v.result->config.to_string() << "'\n";
            } else {
                std::cout << "left as is (" << fanuc::to_string(v.status) << "): " << printable(v.reason) << "\n";
            }
        }
    }
    std::cout << printable(written) << "\n";
    note_motions_not_edited(not_edited, "transferred");
}

}  // namespace cellframe::cli
