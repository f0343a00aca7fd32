// `cellframe ls transfer`: a program of cell A converted for an identical cell B through a common
// fixture (Eq. 22-24; fanuc::transfer, docs/cli.md).

#include <cellframe/cell/cell_transfer.hpp>
#include <cellframe/core/error.hpp>
#include <cellframe/core/format.hpp>
#include <cellframe/core/pose.hpp>
#include <cellframe/fanuc/ls.hpp>
#include <cellframe/fanuc/ls_edit.hpp>
#include <cellframe/frames/frame_table.hpp>
#include <cellframe/frames/point.hpp>
#include <cellframe/teach/fit_frame.hpp>

#include <algorithm>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "alignment.hpp"
#include "common.hpp"
#include "json.hpp"
#include "ls_common.hpp"
#include "ls_robot.hpp"
#include "ls_transfer_robot.hpp"
#include "report_output.hpp"

namespace cellframe::cli {

namespace {

using fanuc::EditReport;
using fanuc::EditStatus;
using fanuc::PointSelection;
using fanuc::Program;

/// Why --uframe-a / --tool-a / --tool-b stop where they do (the point selection options do not:
/// they take any number the program uses).
constexpr const char* uf_table_limit =
    "the frame table of a transfer holds UFRAME[1..9], a FANUC controller's standard user frames (UF 0 is the "
    "robot base and takes no value)";
constexpr const char* ut_table_limit =
    "the frame table of a transfer holds UTOOL[1..10], a FANUC controller's standard tool frames (UT 0 is the "
    "flange and takes no value)";

struct TransferOptions {
    std::string file, fixture_a, fixture_b, points_a, points_b, base_b_t_base_a, alignment;
    std::string calibration_a, calibration_b;  ///< robot A -> robot B (ls_transfer_robot.cpp)
    std::string report;                        ///< --report FILE.html
    std::vector<std::string> uframes_a, tools_a, tools_b;
    bool json = false, brief = false;
    SelectionOptions sel;
    OutputOptions out;
    RobotOptions robot;
};

/// The alignment from --fixture-a/-b, --base-b-t-base-a, --alignment (a `cell align --json`
/// document) or from the alignment point files (Eq. 22; alignment.hpp, the code `cell align` runs).
Alignment align(const TransferOptions& o) {
    Alignment al;
    if (!o.fixture_a.empty()) {
        const Pose fa = parse_xyzwpr_option(o.fixture_a, "--fixture-a");
        const Pose fb = parse_xyzwpr_option(o.fixture_b, "--fixture-b");
        al.baseB_T_baseA = cell_base_transform(fa, fb);
        al.method = "fixture frames";
        return al;
    }
    if (!o.base_b_t_base_a.empty()) {
        al.baseB_T_baseA = parse_xyzwpr_option(o.base_b_t_base_a, "--base-b-t-base-a");
        al.method = "base_B_T_base_A given (--base-b-t-base-a)";
        return al;
    }
    if (!o.alignment.empty()) {
        al.baseB_T_baseA = read_alignment_json(o.alignment);
        al.method = message("base_B_T_base_A read from ", o.alignment, " (cell align --json)");
        return al;
    }
    return align_from_points(o.points_a, o.points_b, "ls transfer");
}

/// Refuses (UsageError) a program whose selected points use a UF not given with --uframe-a,
/// naming each such UF and a point that uses it, before anything is transferred. A point whose UF
/// is given but whose UT number does not exist is the library's Error(OutOfRange), as fanuc::transfer
/// would report it, and comes first; a point whose UF is missing is not looked at further.
void check_uframes_given(const Program& prog, const PointSelection& sel, const std::set<int>& uf_given,
                         const FrameTable& frames_a) {
    std::map<int, std::vector<int>> missing_uf;  // UF -> points
    Program probe = prog;                        // edit_points visits exactly the groups fanuc::transfer will transform
    (void)fanuc::edit_points(probe, sel, [&](const CartesianPoint& p) {
        if (p.uframe != 0 && uf_given.count(p.uframe) == 0) {
            missing_uf[p.uframe];
        } else {
            (void)frames_a.utool(p.utool);  // Error(OutOfRange) for a UT number outside the table
        }
        return p;
    });
    if (missing_uf.empty()) return;
    std::ostringstream os;
    os << "the program's selected points use ";
    bool first = true;
    for (auto& [uf, pts] : missing_uf) {
        for (const auto& p : prog.positions) {
            for (const auto& g : p.groups) {
                if (g.uframe && *g.uframe == uf && g.taught && g.representation == fanuc::Representation::Cartesian &&
                    sel.matches(p, g)) {
                    pts.push_back(p.number);
                }
            }
        }
        os << (first ? "" : ", ") << "UF " << uf << " (P[" << pts.front() << "]"
           << (pts.size() > 1 ? " and others" : "") << ")";
        first = false;
    }
    os << " whose value in cell A is not given: pass --uframe-a N=X,Y,Z,W,P,R (UFRAME[N] of cell A, in R) for each";
    throw UsageError(os.str());
}

/// `ls transfer --calibration-a --calibration-b`: the options checked, the program read and its
/// frames checked here as for the cell transfer, the transfer itself in ls_transfer_robot.cpp.
void run_robot_to_robot(const TransferOptions& o, const FrameTable& frames_a, const std::set<int>& uf_given,
                        const std::set<int>& ut_given, const std::vector<RobotTool>& tools_b) {
    if (o.calibration_a.empty() || o.calibration_b.empty()) {
        throw UsageError(
            "--calibration-a and --calibration-b go together: the calibration files of robot A and robot B "
            "('cellframe calibrate -o')");
    }
    if (!o.robot.axis_offsets.empty() || o.robot.arm_base_fixed || o.robot.robot_group != 1) {
        throw UsageError(
            "--axis-offset, --arm-base-fixed and --robot-group are for the cell transfer with nominal kinematics: "
            "the robot A -> robot B transfer (--calibration-a/-b) converts group 1, the calibrated arm");
    }
    CalibratedTransferInput in;
    in.file = o.file;
    in.calibration_a = o.calibration_a;
    in.calibration_b = o.calibration_b;
    in.robot = o.robot.robot;
    in.frames_a = frames_a;
    in.utools_given = ut_given;
    in.tools_b = tools_b;
    in.skip_unsolved = o.robot.skip_unsolved;
    in.json = o.json;
    in.brief = o.brief;
    in.selection = make_selection(o.sel);
    if (in.selection.groups.empty()) in.selection.groups = {1};  // the calibrated arm
    const std::filesystem::path out = resolve_output(o.file, o.out);
    const bool aligned =
        !o.fixture_a.empty() || !o.points_a.empty() || !o.base_b_t_base_a.empty() || !o.alignment.empty();
    if (aligned) {
        in.alignment = align(o);
    } else {
        in.alignment.method = "none given: robot B stands where robot A stood (base_B_T_base_A = identity)";
    }
    Program prog = fanuc::read_ls(o.file);
    check_selection(prog, o.sel, in.selection, fanuc::FrameScope::Any);
    check_uframes_given(prog, in.selection, uf_given, frames_a);
    run_calibrated_transfer(prog, in, out, o.out);
}

void run_transfer(const TransferOptions& o) {
    const bool frames_given = !o.fixture_a.empty() || !o.fixture_b.empty();
    const bool points_given = !o.points_a.empty() || !o.points_b.empty();
    const int ways =
        int{frames_given} + int{points_given} + int{!o.base_b_t_base_a.empty()} + int{!o.alignment.empty()};
    const bool calibrated = !o.calibration_a.empty() || !o.calibration_b.empty();
    if (ways != 1 && !(calibrated && ways == 0)) {
        throw UsageError(
            "give the alignment of the cells in exactly one way: the fixture as frames (--fixture-a and "
            "--fixture-b), as alignment points (--points-a and --points-b), base_B_T_base_A itself "
            "(--base-b-t-base-a X,Y,Z,W,P,R) or the result of cell align (--alignment align.json)");
    }
    if (frames_given && (o.fixture_a.empty() || o.fixture_b.empty())) {
        throw UsageError("--fixture-a and --fixture-b go together: the fixture frame measured in cell A and in cell B");
    }
    if (points_given && (o.points_a.empty() || o.points_b.empty())) {
        throw UsageError(
            "--points-a and --points-b go together: the alignment points measured in cell A and in cell B");
    }
    FrameTable frames_a;
    std::set<int> uf_given;
    for (const auto& s : o.uframes_a) {
        const auto [n, pose] = parse_numbered_pose_option(s, "--uframe-a", 1, max_uframe, uf_table_limit);
        if (!uf_given.insert(n).second) throw UsageError(message("--uframe-a gives UF ", n, " twice"));
        frames_a.set_uframe(n, pose);
    }
    std::set<int> ut_a;
    for (const auto& s : o.tools_a) {
        const auto [n, pose] = parse_numbered_pose_option(s, "--tool-a", 1, max_utool, ut_table_limit);
        if (!ut_a.insert(n).second) throw UsageError(message("--tool-a gives UT ", n, " twice"));
        frames_a.set_utool(n, pose);
    }
    std::vector<RobotTool> tools_b;
    for (const auto& s : o.tools_b) {
        const auto [n, pose] = parse_numbered_pose_option(s, "--tool-b", 1, max_utool, ut_table_limit);
        if (ut_a.count(n) == 0) {
            throw UsageError(message("--tool-b gives UT ", n, " of robot B but --tool-a does not give UT ", n,
                                     " of robot A: the correction needs both"));
        }
        for (const auto& t : tools_b) {
            if (t.utool == n) throw UsageError(message("--tool-b gives UT ", n, " twice"));
        }
        tools_b.push_back({n, pose});
    }
    if (calibrated) {
        if (!o.report.empty()) {
            throw UsageError(
                "--report is not available for the robot A -> robot B transfer (--calibration-a/-b) yet: run "
                "without --report (the text and --json list every point)");
        }
        run_robot_to_robot(o, frames_a, uf_given, ut_a, tools_b);
        return;
    }
    const PointSelection sel = make_selection(o.sel);
    const std::filesystem::path out = resolve_output(o.file, o.out);
    check_report_path(o.report, o.out.force, {o.file, out});
    const RobotSetup robot = prepare_robot(o.robot);

    const Alignment al = align(o);

    Program prog = fanuc::read_ls(o.file);
    check_selection(prog, o.sel, sel, fanuc::FrameScope::Any);
    check_uframes_given(prog, sel, uf_given, frames_a);
    const fanuc::CellTransferJointEdit t = robot_transfer(prog, frames_a, al.baseB_T_baseA, tools_b, sel, robot);
    const fanuc::JointEditReport& r = t.report;
    std::map<std::pair<int, int>, double> sigma_of;  // (point, group) -> transfer 1 sigma
    if (al.cells && al.cells->sigma_mm > 0.0) {
        const PositionIndex index(prog);  // one lookup per entry: find_position would make this quadratic
        for (const auto& e : r.entries) {
            if (e.status != EditStatus::Changed && e.status != EditStatus::Unchanged) continue;
            if (!e.before) continue;  // a joint point (no Cartesian values)
            const auto* g = index.find(e.point)->group(e.group);
            const Eigen::Vector3d baseA_p =
                frames_a.uframe(g->uframe.value_or(0)) * Pose::from_xyzwpr(*e.before).translation();
            sigma_of[{e.point, e.group}] = al.cells->transfer_sigma_mm(baseA_p, al.cells->sigma_mm);
        }
    }
    report::ProgramEditOptions what;
    what.edit = "transfer to cell B: each point by its UF's offset Oc (Eq. 22-24); baseB_T_baseA = " +
                xyzwpr_text(al.baseB_T_baseA.xyzwpr());
    const std::string html = o.report.empty()
                                 ? std::string()
                                 : report::program_edit_report(prog, r, report_info("ls transfer", o.file), what);
    const std::string written = finish_output(prog, out, o.out);
    if (!o.report.empty()) std::cerr << "cellframe: " << printable(write_report(o.report, html, o.out.force)) << "\n";
    const MotionsNotEdited not_edited = motions_not_edited(prog);

    if (o.json) {
        json j = {{"command", "ls transfer"}, {"input", o.file}, {"output", output_json(out, o.out)}};
        j["alignment"] = alignment_json(al);
        json ufj = json::object();
        for (const auto& u : t.uframe_offsets) ufj[std::to_string(u.uframe)] = to_json(u.offset);
        j["uframe_offsets"] = ufj;
        j["motions_not_edited"] = to_json(not_edited);
        j = merge(merge(j, to_json(r, prog)), robot_json(r, robot));
        for (auto& e : j["entries"]) {
            const auto it = sigma_of.find({e["point"].get<int>(), e["group"].get<int>()});
            if (it != sigma_of.end()) e["transfer_sigma_mm"] = it->second;
        }
        print_json(j);
        note_motions_not_edited(not_edited, "transferred");
        return;
    }
    std::cout << "Transfer " << printable(prog.name) << " (" << printable(o.file)
              << ") from cell A to cell B (Eq. 22-24: each point moves by Oc = UF_A^-1 * base_B_T_base_A * UF_A in its "
                 "UF)\n";
    std::cout << "  alignment: " << al.method << "\n";
    print_alignment_fits(std::cout, al);
    std::cout << "  base_B_T_base_A  " << xyzwpr_text(al.baseB_T_baseA.xyzwpr()) << "\n";
    if (al.cells) {
        std::cout << "  measurement noise estimated from the fits: " << format_number(al.cells->sigma_mm)
                  << " mm per coordinate";
        if (!sigma_of.empty()) {
            double worst = 0.0;
            for (const auto& [k, s] : sigma_of) worst = std::max(worst, s);
            std::cout << "; largest transfer 1-sigma of a point " << format_number(worst) << " mm";
        }
        std::cout << "\n";
    }
    for (const auto& u : t.uframe_offsets) {
        std::cout << "  UF " << u.uframe
                  << " keeps its values; its points move by Oc = " << xyzwpr_text(u.offset.xyzwpr()) << "\n";
    }
    if (!tools_b.empty()) {
        std::cout << "  robot B's tools differ: points absorb UT_B^-1 * UT_A (UTOOL keeps robot A's values)\n";
    }
    print_report(prog, r, o.brief);
    print_robot_report(prog, r, robot, o.brief);
    std::cout << printable(written) << "\n";
    note_nothing_changed(r);
    note_motions_not_edited(not_edited, "transferred");
}

}  // namespace

void add_ls_transfer_command(CLI::App& ls, Action& action) {
    auto o = std::make_shared<TransferOptions>();
    CLI::App* s = ls.add_subcommand(
        "transfer",
        "Convert a program taught in cell A for an identical cell B (Eq. 22-24): a common fixture measured in both "
        "cells gives base_B_T_base_A = fixture_B * fixture_A^-1; cell B's UFRAMEs keep cell A's values (Eq. 23) and "
        "each point moves by Oc = UF_A^-1 * base_B_T_base_A * UF_A (Eq. 24). Needs UFRAME[N] of cell A for every UF "
        "the points use (--uframe-a), except UF 0.");
    s->add_option("FILE", o->file, "The .LS program of cell A (never modified without --in-place)")->required();
    s->add_option("--fixture-a", o->fixture_a, "The fixture frame measured in cell A, base_A_T_fixture X,Y,Z,W,P,R")
        ->type_name("X,Y,Z,W,P,R");
    s->add_option("--fixture-b", o->fixture_b, "The fixture frame measured in cell B, base_B_T_fixture X,Y,Z,W,P,R")
        ->type_name("X,Y,Z,W,P,R");
    s->add_option(
         "--points-a", o->points_a,
         "Instead of --fixture-a: CSV of alignment points in cell A, per row the fixture point and as measured "
         "(mm) under the header line name,fx,fy,fz,mx,my,mz (required: 6 numbers could be a pose), e.g. "
         "F1,400,0,0,1886.37,-196.47,200; or measured x,y,z only (then paired by row with --points-b); "
         "fitted with fit_frame. ';' with decimal commas is read too (F1;400;0;0;1886,37;-196,47;200)")
        ->type_name("A.csv");
    s->add_option("--points-b", o->points_b, "The same alignment points measured in cell B (CSV, same layout)")
        ->type_name("B.csv");
    s->add_option("--base-b-t-base-a", o->base_b_t_base_a,
                  "Instead of the fixture: base_B_T_base_A itself, X,Y,Z,W,P,R, as `cellframe cell align` prints it")
        ->type_name("X,Y,Z,W,P,R");
    s->add_option("--alignment", o->alignment,
                  "Instead of the fixture: the JSON document of `cellframe cell align --json` (its baseB_T_baseA)")
        ->type_name("align.json");
    s->add_option("--uframe-a", o->uframes_a, "UFRAME[N] of cell A in R, N=X,Y,Z,W,P,R; repeat for each UF used")
        ->type_name("N=X,Y,Z,W,P,R");
    s->add_option("--tool-a", o->tools_a,
                  "UTOOL[N] as taught on robot A, N=X,Y,Z,W,P,R (only with --tool-b, when robot B's tool differs)")
        ->type_name("N=X,Y,Z,W,P,R");
    s->add_option("--tool-b", o->tools_b,
                  "UTOOL[N] as taught on robot B; the points absorb UT_B^-1 * UT_A and cell B keeps robot A's UTOOL "
                  "values")
        ->type_name("N=X,Y,Z,W,P,R");
    s->add_option("--calibration-a", o->calibration_a,
                  "Robot A -> robot B: the calibration file of robot A ('cellframe calibrate -o'); with "
                  "--calibration-b every point (Cartesian and joint, group 1) is converted so that robot B really "
                  "reaches where robot A really reached; alignment optional (default: B where A stood)")
        ->type_name("A.json");
    s->add_option("--calibration-b", o->calibration_b,
                  "Robot A -> robot B: the calibration file of robot B (the same robot model)")
        ->type_name("B.json");
    add_selection_options(*s, o->sel);
    add_robot_options(*s, o->robot, RobotEditKind::Transfer);
    add_output_options(*s, o->out);
    add_report_option(*s, o->report);
    s->add_flag("--brief", o->brief, "Print the summary only, not every point");
    s->add_flag("--json", o->json, "Print the report as JSON");
    s->footer(
        "Example: cellframe ls transfer PICK.LS --fixture-a 1200,300,0,0,0,90 --fixture-b 1180,310,2,0,0,89.5 "
        "--uframe-a 1=1200,300,0,0,0,90 -o PICK_B.LS\n"
        "Example: cellframe ls transfer PICK.LS --calibration-a calA.json --calibration-b calB.json --tool-a "
        "1=0,0,150,0,0,0 -o PICK_B.LS   (robot A -> robot B; docs/cli.md, \"Robot A to robot B\")");
    s->callback([&action, o] { action = [o] { run_transfer(*o); }; });
}

}  // namespace cellframe::cli
