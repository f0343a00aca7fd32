// `cellframe robot list|show`, `cellframe fk` and `cellframe ik`: robot models and the kinematics of
// kinematics/robot.hpp from the command line (docs/cli.md, "Robot models and kinematics").
//
// Frames: the pose of fk and the target of ik are uf_T_tool, the tool (--utool: flange_T_tool;
// default the flange) in the user frame (--uframe: base_T_uf; default the base R), as a pendant
// shows a Cartesian position: base_T_flange = base_T_uf · uf_T_tool · flange_T_tool⁻¹.

#include <cellframe/core/error.hpp>
#include <cellframe/core/format.hpp>
#include <cellframe/core/pose.hpp>
#include <cellframe/frames/point.hpp>
#include <cellframe/kinematics/robot.hpp>

#include <array>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common.hpp"
#include "csv_out.hpp"
#include "json.hpp"
#include "robot_model.hpp"

namespace cellframe::cli {

namespace {

// ---- shared ------------------------------------------------------------------------------------

/// The options fk and ik share.
struct KinematicsOptions {
    CLI::App* sub = nullptr;
    std::string robot;
    std::string utool;   ///< flange_T_tool, X,Y,Z,W,P,R
    std::string uframe;  ///< base_T_uf, X,Y,Z,W,P,R
    std::string config;  ///< ik --config
    std::string near;    ///< ik --near J1,...,J6
    bool json = false;
    bool csv = false;  ///< ik --csv: the solutions as a table
};

void add_frame_options(CLI::App* s, KinematicsOptions& o) {
    s->add_option("--robot", o.robot, "The robot: a preset (" + robot_preset_names() + ") or a model file FILE.json")
        ->required()
        ->type_name("NAME|FILE.json");
    s->add_option("--utool", o.utool,
                  "The tool frame UTOOL (flange_T_tool) the pose is of; default the flange (UTOOL all zero)")
        ->type_name("X,Y,Z,W,P,R");
    s->add_option("--uframe", o.uframe,
                  "The user frame UFRAME (base_T_uf) the pose is in; default the robot's base R (UF 0)")
        ->type_name("X,Y,Z,W,P,R");
    s->add_flag("--json", o.json, "Print JSON (full double precision)");
    s->allow_extras();  // the values follow the options; negative numbers must not be read as options
}

/// The numbers after the options (one argument "0,-90,0,..." or several), refusing what looks
/// like a misspelt option.
std::vector<double> trailing_values(const CLI::App& sub, const std::string& command, const std::string& what) {
    std::vector<double> values;
    for (const auto& arg : sub.remaining()) {
        if (arg.size() > 1 && arg[0] == '-' && (std::isalpha(static_cast<unsigned char>(arg[1])) || arg[1] == '-')) {
            throw UsageError(message("unknown option ", arg, " for ", command));
        }
        const auto v = parse_number_list(arg, what);
        values.insert(values.end(), v.begin(), v.end());
    }
    return values;
}

Joints joints_from(const std::vector<double>& v, const std::string& what, const std::string& example) {
    if (v.size() != 6) {
        throw UsageError(message(what, " expects 6 joint values J1,...,J6 (deg, as the pendant shows them), got ",
                                 v.size(), "; e.g. ", example));
    }
    for (std::size_t i = 0; i < 6; ++i) {
        if (std::abs(v[i]) > tol::max_angle_deg) {
            throw UsageError(message(what, ": J", i + 1, " = ", v[i], " is beyond ±", tol::max_angle_deg,
                                     " deg (the plausibility limit): check the value and its unit"));
        }
    }
    return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

std::string joints_row(const Joints& q) {
    std::string s;
    for (std::size_t i = 0; i < 6; ++i)
        s += (i ? "  " : "") + std::string("J") + std::to_string(i + 1) + " " + num_w(q[i], 9);
    return s;
}

json joints_json(const Joints& q) { return json(std::vector<double>(q.begin(), q.end())); }

json distances_json(const SingularityDistances& d) {
    return {{"wrist_deg", d.wrist_deg}, {"shoulder_mm", d.shoulder_mm}, {"elbow_deg", d.elbow_deg}};
}

std::string distances_text(const SingularityDistances& d) {
    return message("wrist ", format_number(d.wrist_deg, 3), " deg, shoulder ", format_number(d.shoulder_mm, 3),
                   " mm, elbow ", format_number(d.elbow_deg, 3), " deg");
}

/// The limit check's message, or "" within the limits.
std::string limit_problem(const Robot& robot, const Joints& q) {
    try {
        robot.check_limits(q);
    } catch (const Error& e) {
        return e.what();
    }
    return {};
}

struct Frames {
    Pose flange_T_tool;
    Pose base_T_uf;
    bool tool_given = false;
    bool uframe_given = false;
};

Frames frames_of(const KinematicsOptions& o) {
    Frames f;
    if (!o.utool.empty()) {
        f.flange_T_tool = parse_xyzwpr_option(o.utool, "--utool");
        f.tool_given = true;
    }
    if (!o.uframe.empty()) {
        f.base_T_uf = parse_xyzwpr_option(o.uframe, "--uframe");
        f.uframe_given = true;
    }
    return f;
}

std::string frames_line(const Frames& f) {
    return message("the ", f.tool_given ? "tool (--utool)" : "flange", " in ",
                   f.uframe_given ? "the user frame (--uframe)" : "the base R");
}

json frames_json(const Frames& f) {
    return {{"utool", f.tool_given ? to_json(f.flange_T_tool.xyzwpr()) : json(nullptr)},
            {"uframe", f.uframe_given ? to_json(f.base_T_uf.xyzwpr()) : json(nullptr)}};
}

// ---- robot list / show --------------------------------------------------------------------------

void run_robot_list(bool as_json) {
    if (as_json) {
        json list = json::array();
        for (const auto& p : robot_presets()) {
            list.push_back({{"name", p.name}, {"also", p.long_name}, {"model", p.make().name()}});
        }
        print_json({{"command", "robot list"}, {"presets", list}});
        return;
    }
    std::cout << "Robot presets (--robot NAME; the long names are accepted too):\n";
    for (const auto& p : robot_presets()) {
        std::cout << "  " << pad(p.name, 13) << pad(p.long_name, 20) << p.make().name() << "\n";
    }
    std::cout << "A model file (--robot FILE.json) starts from one: cellframe robot show NAME --json > FILE.json\n";
}

void run_robot_show(const std::string& value, bool as_json) {
    const Robot robot = load_robot(value, "robot show");
    const RobotModel& m = robot.model();
    if (as_json) {
        std::cout << robot_to_json(m);  // exactly a model file: `robot show X --json > X.json` reads back
        return;
    }
    const auto row = [](const char* label, const auto& a, int decimals) {
        std::cout << "  " << pad(label, 18);
        for (std::size_t i = 0; i < a.size(); ++i) std::cout << num_w(static_cast<double>(a[i]), 9, decimals);
        std::cout << "\n";
    };
    const OpwGeometry& g = m.geometry;
    std::cout << "Robot " << printable(m.name) << " (" << printable(value) << ")\n"
              << "OPW geometry (mm): a1 " << format_number(g.a1, 3) << "  a2 " << format_number(g.a2, 3) << "  b "
              << format_number(g.b, 3) << "  c1 " << format_number(g.c1, 3) << "  c2 " << format_number(g.c2, 3)
              << "  c3 " << format_number(g.c3, 3) << "  c4 " << format_number(g.c4, 3) << "\n"
              << "  " << pad("joints", 18);
    for (int k = 1; k <= 6; ++k) std::cout << std::string(7, ' ') << 'J' << k;
    std::cout << "\n";
    row("min (deg)", m.limits.min_deg, 3);
    row("max (deg)", m.limits.max_deg, 3);
    row("speed (deg/s)", m.max_speed_deg_s, 1);
    row("accel (deg/s2)", m.max_accel_deg_s2, 1);
    row("mapping offset", m.mapping.offset_deg, 3);
    row("mapping sign", m.mapping.sign, 0);
    std::cout << "  J2/J3 coupled (FANUC J3 from the horizontal): " << (m.mapping.j2_j3_coupled ? "yes" : "no") << "\n"
              << "base_T_foot (the OPW foot in the base R): " << xyzwpr_text(m.base_T_foot.xyzwpr()) << "\n"
              << "CONFIG turns of J" << m.config_convention.turn_joints[0] + 1 << ", J"
              << m.config_convention.turn_joints[1] + 1 << ", J" << m.config_convention.turn_joints[2] + 1
              << "; F when J5 " << (m.config_convention.flip_when_j5_positive ? "> 0" : "< 0") << "\n";
}

// ---- fk -----------------------------------------------------------------------------------------

void run_fk(const KinematicsOptions& o) {
    const Robot robot = load_robot(o.robot);
    const Frames f = frames_of(o);
    const Joints q = joints_from(trailing_values(*o.sub, "fk", "the joints"), "fk",
                                 "cellframe fk --robot lrmate200id 0,0,0,0,-90,0");
    const Pose base_T_flange = robot.forward(q);
    const Pose uf_T_tool = f.base_T_uf.inverse() * base_T_flange * f.flange_T_tool;
    const Config c = robot.config_of(q);
    const std::string limits = limit_problem(robot, q);
    const SingularityDistances d = robot.singularity_distances(q);
    if (o.json) {
        print_json(merge({{"command", "fk"}, {"robot", robot.name()}, {"joints_deg", joints_json(q)}},
                         merge(frames_json(f), {{"pose", to_json(uf_T_tool)},
                                                {"base_T_flange", to_json(base_T_flange)},
                                                {"config", c.to_string()},
                                                {"within_limits", limits.empty()},
                                                {"limit_problem", limits.empty() ? json(nullptr) : json(limits)},
                                                {"singularity_distances", distances_json(d)}})));
        return;
    }
    std::cout << "Robot " << printable(robot.name()) << ", joints (deg): " << joints_row(q) << "\n"
              << "Pose of " << frames_line(f) << " (mm, deg):\n  " << xyzwpr_text(uf_T_tool.xyzwpr()) << "\n"
              << "CONFIG '" << c.to_string() << "'\n";
    if (f.tool_given || f.uframe_given)
        std::cout << "Flange in the base R: " << xyzwpr_text(base_T_flange.xyzwpr()) << "\n";
    std::cout << "Limits: " << (limits.empty() ? "every joint within its limits" : limits) << "\n"
              << "Singularity distances: " << distances_text(d) << "\n";
}

// ---- ik -----------------------------------------------------------------------------------------

/// `ik --csv`: one row per solution, config,j1..j6 (deg),within_limits,limit_problem,wrist_deg,
/// shoulder_mm,elbow_deg (the singularity distances), numbers in full precision.
void print_solutions_csv(const Robot& robot, const std::vector<IkSolution>& chosen) {
    std::cout << "config,j1,j2,j3,j4,j5,j6,within_limits,limit_problem,wrist_deg,shoulder_mm,elbow_deg\n";
    for (const IkSolution& s : chosen) {
        const SingularityDistances d = robot.singularity_distances(s.joints_deg);
        std::cout << csv_text(s.config.to_string());
        for (double q : s.joints_deg) std::cout << "," << csv_number(q);
        std::cout << "," << (s.within_limits ? "yes" : "no") << "," << csv_text(limit_problem(robot, s.joints_deg))
                  << "," << csv_number(d.wrist_deg) << "," << csv_number(d.shoulder_mm) << ","
                  << csv_number(d.elbow_deg) << "\n";
    }
}

void run_ik(const KinematicsOptions& o) {
    refuse_csv_with_json(o.csv, o.json);
    const Robot robot = load_robot(o.robot);
    const Frames f = frames_of(o);
    const std::vector<double> v = trailing_values(*o.sub, "ik", "the pose");
    if (v.size() != 6) {
        throw UsageError(message("ik expects the pose as 6 numbers X,Y,Z,W,P,R (mm, deg), got ", v.size(),
                                 "; e.g. cellframe ik --robot lrmate200id 465,0,365,180,-90,0"));
    }
    if (!o.config.empty() && !o.near.empty()) {
        throw UsageError("--config and --near choose the solution in two ways: give one (or neither for all)");
    }
    for (std::size_t i = 0; i < 6; ++i) {  // the plausibility limits, as a usage error (as for the options)
        const double limit = i < 3 ? tol::max_length_mm : tol::max_angle_deg;
        if (std::abs(v[i]) > limit) {
            throw UsageError(message("ik: ", "XYZWPR"[i], " = ", v[i], " is beyond ±", limit, i < 3 ? " mm" : " deg",
                                     " (the plausibility limit): check the value and its unit"));
        }
    }
    const Pose uf_T_tool = Pose::from_xyzwpr({v[0], v[1], v[2], v[3], v[4], v[5]});
    const Pose base_T_flange = f.base_T_uf * uf_T_tool * f.flange_T_tool.inverse();

    std::vector<IkSolution> chosen;
    std::string how;
    if (!o.config.empty()) {
        Config c;
        try {
            c = Config::parse(o.config);
        } catch (const Error& e) {
            throw UsageError(message("--config: ", e.what()));
        }
        const Joints q = robot.solve(base_T_flange, c);
        chosen.push_back({q, robot.config_of(q), robot.within_limits(q)});
        how = "the solution with CONFIG '" + c.to_string() + "'";
    } else if (!o.near.empty()) {
        const Joints seed = joints_from(parse_number_list(o.near, "--near"), "--near", "--near 0,0,0,0,-90,0");
        chosen.push_back(robot.solve_nearest(base_T_flange, seed));
        how = "the solution within the limits nearest --near (the shortest joint move)";
    } else {
        const IkSolutions all = robot.inverse(base_T_flange);
        if (all.empty()) (void)robot.solve_nearest(base_T_flange, Joints{});  // throws Unreachable with the reach
        chosen.assign(all.begin(), all.end());
        how = message("every solution (", chosen.size(), "), turn numbers 0");
    }
    if (o.csv) {
        print_solutions_csv(robot, chosen);
        return;
    }
    if (o.json) {
        json list = json::array();
        for (const IkSolution& s : chosen) {
            const std::string limits = limit_problem(robot, s.joints_deg);
            list.push_back({{"joints_deg", joints_json(s.joints_deg)},
                            {"config", s.config.to_string()},
                            {"within_limits", s.within_limits},
                            {"limit_problem", limits.empty() ? json(nullptr) : json(limits)},
                            {"singularity_distances", distances_json(robot.singularity_distances(s.joints_deg))}});
        }
        print_json(
            merge({{"command", "ik"}, {"robot", robot.name()}, {"pose", to_json(uf_T_tool.xyzwpr())}},
                  merge(frames_json(f), {{"base_T_flange", to_json(base_T_flange)},
                                         {"chosen_by", o.config.empty() ? (o.near.empty() ? "all" : "near") : "config"},
                                         {"solutions", list}})));
        return;
    }
    std::cout << "Robot " << printable(robot.name()) << ", pose of " << frames_line(f) << " (mm, deg):\n  "
              << xyzwpr_text(uf_T_tool.xyzwpr()) << "\n";
    if (f.tool_given || f.uframe_given)
        std::cout << "Flange in the base R: " << xyzwpr_text(base_T_flange.xyzwpr()) << "\n";
    std::cout << pad(how, 0) << ":\n";
    for (const IkSolution& s : chosen) {
        const std::string limits = limit_problem(robot, s.joints_deg);
        std::cout << "  '" << s.config.to_string() << "'  " << joints_row(s.joints_deg) << "\n"
                  << "      " << (limits.empty() ? "within the limits" : limits) << "; singularity distances "
                  << distances_text(robot.singularity_distances(s.joints_deg)) << "\n";
    }
}

}  // namespace

void add_robot_commands(CLI::App& app, Action& action) {
    // robot list | show
    CLI::App* robot = app.add_subcommand("robot", "Robot models: the presets and model files of --robot");
    auto list_json = std::make_shared<bool>(false);
    CLI::App* list = robot->add_subcommand("list", "List the robot presets");
    list->add_flag("--json", *list_json, "Print JSON");
    list->footer("Example: cellframe robot list");
    list->callback([&action, list_json] { action = [list_json] { run_robot_list(*list_json); }; });

    auto show_name = std::make_shared<std::string>();
    auto show_json = std::make_shared<bool>(false);
    CLI::App* show = robot->add_subcommand("show", "Print a robot model: geometry, joint mapping, limits, CONFIG");
    show->add_option("NAME", *show_name, "A preset (" + robot_preset_names() + ") or a model file FILE.json")
        ->required();
    show->add_flag("--json", *show_json, "Print the model as a model file (the format --robot FILE.json reads)");
    show->footer(
        "Example: cellframe robot show lrmate200id\n"
        "         cellframe robot show lrmate200id --json > cell3.json   # then edit the limits, --robot cell3.json");
    show->callback([&action, show_name, show_json] {
        action = [show_name, show_json] { run_robot_show(*show_name, *show_json); };
    });

    // fk
    auto fk = std::make_shared<KinematicsOptions>();
    CLI::App* f = app.add_subcommand("fk", "Forward kinematics: joints → the pose (X,Y,Z,W,P,R) with its CONFIG");
    fk->sub = f;
    add_frame_options(f, *fk);
    f->footer(
        "JOINTS: J1,...,J6 in degrees as the pendant shows them, after the options.\n"
        "Prints the pose of the tool in the user frame, the CONFIG, the joint limits and the distances to the\n"
        "wrist, shoulder and elbow singularities.\n"
        "Example: cellframe fk --robot lrmate200id --utool 0,0,100,0,0,0 10,20,-30,40,-50,60");
    f->callback([&action, fk] { action = [fk] { run_fk(*fk); }; });

    // ik
    auto ik = std::make_shared<KinematicsOptions>();
    CLI::App* i = app.add_subcommand(
        "ik",
        "Inverse kinematics: a pose (X,Y,Z,W,P,R) → every joint solution, or the one of a CONFIG or nearest joints");
    ik->sub = i;
    add_frame_options(i, *ik);
    i->add_option("--config", ik->config,
                  "Only the solution with this CONFIG, as the controller moves to a Cartesian point (turn numbers "
                  "included)")
        ->type_name("'N U T, 0, 0, 0'");
    i->add_option("--near", ik->near, "Only the solution within the limits nearest these joints (the shortest move)")
        ->type_name("J1,...,J6");
    i->add_flag("--csv", ik->csv,
                "Print the solutions as CSV: config,j1..j6,within_limits,limit_problem,wrist_deg,shoulder_mm,elbow_deg "
                "(full precision)");
    i->footer(
        "POSE: X,Y,Z,W,P,R (mm, deg) of the tool in the user frame, after the options.\n"
        "Without --config or --near: every solution (up to 8, turn numbers 0) with its CONFIG, limits and\n"
        "singularity distances. Exit 2 when the pose is out of reach, or the chosen solution is beyond a limit.\n"
        "Example: cellframe ik --robot lrmate200id --config 'N U T, 0, 0, 0' 400,100,300,180,0,0\n"
        "Example: cellframe ik --robot lrmate200id --csv 400,100,300,180,0,0 > solutions.csv");
    i->callback([&action, ik] { action = [ik] { run_ik(*ik); }; });
}

}  // namespace cellframe::cli
