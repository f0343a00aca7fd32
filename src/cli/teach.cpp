// `cellframe teach tool|frame`: UTOOL and UFRAME from touched poses or points in a CSV file,
// printed with their diagnostics the way a pendant shows a setup screen (teach_tool_points,
// teach_tool_six_point, teach_user_frame_three_point / four_point, fit_frame; docs/teaching.md).

#include <cellframe/core/error.hpp>
#include <cellframe/core/format.hpp>
#include <cellframe/core/pose.hpp>
#include <cellframe/core/tolerances.hpp>
#include <cellframe/core/warning.hpp>
#include <cellframe/teach/fit_frame.hpp>
#include <cellframe/teach/teach.hpp>

#include <cstddef>
#include <iostream>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common.hpp"
#include "csv_out.hpp"
#include "json.hpp"
#include "report_output.hpp"

namespace cellframe::cli {

namespace {

struct ToleranceOptions {
    double residual_warn_mm = TeachTolerances{}.residual_warn_mm;
    double min_rotation_deg = TeachTolerances{}.min_rotation_deg;
    double min_move_mm = TeachTolerances{}.min_move_mm;
};

TeachTolerances make_tolerances(const ToleranceOptions& t) {
    TeachTolerances tol;
    tol.residual_warn_mm = t.residual_warn_mm;
    tol.min_rotation_deg = t.min_rotation_deg;
    tol.min_move_mm = t.min_move_mm;
    return tol;
}

void print_warnings(const std::vector<Warning>& ws) {
    if (ws.empty()) std::cout << "  no warnings\n";
    for (const auto& w : ws) std::cout << "  WARNING " << to_string(w.kind) << ": " << printable(w.message) << "\n";
}

Pose row_pose(const CsvRow& r) {
    return Pose::from_xyzwpr({r.values[0], r.values[1], r.values[2], r.values[3], r.values[4], r.values[5]});
}

// ---- teach tool -------------------------------------------------------------------------------

struct ToolOptions {
    std::string file, method = "points", report;
    bool json = false, force = false;
    bool csv = false;  ///< --csv: the residual of every touch as a table on stdout
    ToleranceOptions tol;
};

void run_teach_tool(const ToolOptions& o) {
    const bool six = o.method == "six-xz" || o.method == "six-xy";
    if (o.method != "points" && o.method != "three" && !six) {
        throw UsageError("--method " + o.method + " is not a tool method: use points, three, six-xz or six-xy");
    }
    refuse_csv_with_json(o.csv, o.json);
    const TeachTolerances tol = make_tolerances(o.tol);
    check_report_path(o.report, o.force, {o.file});
    const auto rows = read_csv(o.file, {{CsvKind::Pose, true}}, "teach tool",
                               "per row a flange pose x,y,z,w,p,r (mm, deg), recorded with UT 0")
                          .rows;
    std::vector<Pose> poses;
    for (const auto& r : rows) poses.push_back(row_pose(r));
    const std::size_t n_orient = six ? 3 : 0;
    if (poses.size() < 3 + n_orient) {
        fail(ErrorCode::TooFewInputs, o.file, " holds ", poses.size(), " poses; the ",
             six ? "six-point method needs at least 3 touches followed by the orient origin, +X and +" +
                       std::string(o.method == "six-xz" ? "Z" : "Y") + " poses (6 rows)"
                 : std::string("method needs at least 3 touches"),
             ": add poses");
    }
    if (o.method == "three" && poses.size() != 3) {
        fail(ErrorCode::InvalidArgument, o.file, " holds ", poses.size(),
             " poses; the three-point method takes exactly 3: use --method points for N touches");
    }
    const std::span<const Pose> touches(poses.data(), poses.size() - n_orient);
    ToolFit fit;
    if (!six) {
        fit = teach_tool_points(touches, tol);
    } else {
        const Pose& origin = poses[poses.size() - 3];
        const Pose& xp = poses[poses.size() - 2];
        const Pose& second = poses[poses.size() - 1];
        fit = teach_tool_six_point(touches, origin, xp, second,
                                   o.method == "six-xz" ? SixPointMethod::XZ : SixPointMethod::XY, tol);
    }

    if (!o.report.empty()) {
        report::ReportInfo info = report_info("teach tool --method " + o.method, o.file);
        const std::vector<std::string> names = row_names(rows);
        const std::string written =
            write_report(o.report,
                         report::tool_teach_report(touches, fit, tol, info,
                                                   std::span<const std::string>(names).first(touches.size())),
                         o.force);
        std::cerr << "cellframe: " << printable(written) << "\n";
    }
    if (o.csv) {
        std::cout << "name,rx,ry,rz,residual_mm,deleted_residual_mm,outlier\n";
        for (std::size_t i = 0; i < fit.touches.size(); ++i) {
            const TouchResidual& r = fit.touches[i];
            std::cout << csv_text(rows[i].label.empty() ? "P" + std::to_string(i + 1) : rows[i].label) << ","
                      << csv_number(r.base_r_mm.x()) << "," << csv_number(r.base_r_mm.y()) << ","
                      << csv_number(r.base_r_mm.z()) << "," << csv_number(r.residual_mm) << ","
                      << (r.deleted_residual_mm ? csv_number(*r.deleted_residual_mm) : std::string()) << ","
                      << (r.outlier ? "yes" : "no") << "\n";
        }
        return;
    }
    if (o.json) {
        const json head = {{"command", "teach tool"}, {"method", o.method}, {"input", o.file}};
        print_json(merge(head, to_json(fit, row_names(rows))));
        return;
    }

    const char* title = o.method == "three"    ? "Three Point"
                        : o.method == "points" ? "N Point (least squares)"
                        : o.method == "six-xz" ? "Six Point (XZ)"
                                               : "Six Point (XY)";
    std::cout << "UTOOL Setup / " << title << "   " << printable(o.file) << ": " << touches.size() << " touches"
              << (six ? " + orient origin, +X, +" + std::string(o.method == "six-xz" ? "Z" : "Y") : std::string())
              << "\n";
    for (std::size_t i = 0; i < poses.size(); ++i) {
        std::string label = i < touches.size()    ? "Approach point " + std::to_string(i + 1)
                            : i == touches.size() ? std::string("Orient Origin Point")
                            : i == touches.size() + 1
                                ? std::string("X Direction Point")
                                : std::string(o.method == "six-xz" ? "Z Direction Point" : "Y Direction Point");
        if (!rows[i].label.empty()) label += " (" + printable(rows[i].label) + ")";
        std::cout << "  " << pad(label, 32) << xyzwpr_text(poses[i].xyzwpr()) << "\n";
    }
    std::cout << "Result\n";
    std::cout << "  UTOOL               " << xyzwpr_text(fit.flange_T_tool.xyzwpr()) << "\n";
    std::cout << "  reference point     " << point_text(fit.base_p_reference) << "  (in R)\n";
    std::cout << "  residuals (mm):";
    for (std::size_t i = 0; i < fit.touches.size(); ++i) {
        const auto& r = fit.touches[i];
        std::cout << "  " << (rows[i].label.empty() ? "P" + std::to_string(i + 1) : printable(rows[i].label)) << " "
                  << format_number(r.residual_mm);
        if (r.outlier) std::cout << " (outlier)";
    }
    std::cout << "\n  RMS " << format_number(fit.rms_mm) << " mm, max " << format_number(fit.max_mm) << " mm\n";
    std::cout << "  TCP 1-sigma (mm): x " << format_number(fit.tcp_sigma_mm.x()) << "  y "
              << format_number(fit.tcp_sigma_mm.y()) << "  z " << format_number(fit.tcp_sigma_mm.z()) << "   (noise "
              << format_number(fit.sigma_mm) << " mm, " << fit.dof << " degrees of freedom)\n";
    std::cout << "  largest rotation between approaches " << format_number(fit.max_relative_rotation_deg, 1)
              << " deg; weakest " << format_number(fit.weakest_rotation_deg, 1) << " deg about flange ("
              << format_number(fit.weakest_axis_flange.x(), 2) << ", " << format_number(fit.weakest_axis_flange.y(), 2)
              << ", " << format_number(fit.weakest_axis_flange.z(), 2) << "); condition number "
              << format_number(fit.condition_number, 2) << "\n";
    if (fit.orientation) {
        const auto& or_ = *fit.orientation;
        std::cout << "  orientation: +X move " << format_number(or_.x_move_mm) << " mm, +"
                  << (or_.method == SixPointMethod::XZ ? 'Z' : 'Y') << " move " << format_number(or_.second_move_mm)
                  << " mm, angle between them " << format_number(or_.direction_angle_deg, 2) << " deg\n";
    }
    print_warnings(fit.warnings);
}

// ---- teach frame ------------------------------------------------------------------------------

struct FrameOptions {
    std::string file, method = "three", tool, report;
    bool json = false, force = false;
    ToleranceOptions tol;
};

void run_teach_frame(const FrameOptions& o) {
    if (o.method != "three" && o.method != "four" && o.method != "fit") {
        throw UsageError("--method " + o.method + " is not a frame method: use three, four or fit");
    }
    std::optional<Pose> tool;
    if (!o.tool.empty()) {
        if (o.method == "fit")
            throw UsageError("--tool applies to --method three and four (rows that are flange poses)");
        tool = parse_xyzwpr_option(o.tool, "--tool");
    }
    const TeachTolerances tol = make_tolerances(o.tol);
    check_report_path(o.report, o.force, {o.file});

    if (o.method == "fit") {
        // 6 numbers per row could as well be poses (a tool-touch file): the header says (docs/cli.md)
        const auto rows = read_csv(o.file, {{CsvKind::PointPair, false}}, "teach frame --method fit",
                                   "per row the point in the frame fx,fy,fz then measured in R mx,my,mz (mm), under "
                                   "the header fx,fy,fz,mx,my,mz")
                              .rows;
        std::vector<Eigen::Vector3d> frame_pts, measured;
        for (const auto& r : rows) {
            frame_pts.emplace_back(r.values[0], r.values[1], r.values[2]);
            measured.emplace_back(r.values[3], r.values[4], r.values[5]);
        }
        FitFrameOptions fit_options;
        fit_options.residual_warn_mm = o.tol.residual_warn_mm;
        const FrameFit fit = fit_frame(frame_pts, measured, fit_options);
        if (!o.report.empty()) {
            const std::string written =
                write_report(o.report,
                             report::frame_fit_report(frame_pts, measured, fit, fit_options,
                                                      report_info("teach frame --method fit", o.file), row_names(rows)),
                             o.force);
            std::cerr << "cellframe: " << printable(written) << "\n";
        }
        if (o.json) {
            const json head = {{"command", "teach frame"}, {"method", "fit"}, {"input", o.file}};
            print_json(merge(head, to_json(fit, row_names(rows), "base_T_uf")));
            return;
        }
        std::cout << "UFRAME from " << rows.size() << " points (best fit, Kabsch/Umeyama)   " << printable(o.file)
                  << "\n";
        for (std::size_t i = 0; i < rows.size(); ++i) {
            std::cout << "  " << pad(printable(row_name(rows[i], i)), 18) << "frame " << point_text(frame_pts[i])
                      << "\n"
                      << "  " << pad("", 18) << "in R  " << point_text(measured[i]) << "\n";
        }
        std::cout << "Result\n";
        std::cout << "  UFRAME  " << xyzwpr_text(fit.pose.xyzwpr()) << "\n";
        std::cout << "  residuals (mm):";
        for (std::size_t i = 0; i < rows.size(); ++i) {
            std::cout << "  " << (rows[i].label.empty() ? std::to_string(i + 1) : printable(rows[i].label)) << " "
                      << format_number(fit.residual_mm[i]);
        }
        std::cout << "\n  RMS " << format_number(fit.rms_mm) << " mm, max " << format_number(fit.max_mm) << " mm\n";
        std::cout << "  spread of the frame points (rms along principal axes): "
                  << format_number(fit.frame_spread_mm.x(), 1) << ", " << format_number(fit.frame_spread_mm.y(), 1)
                  << ", " << format_number(fit.frame_spread_mm.z(), 1) << " mm\n";
        print_warnings(fit.warnings);
        return;
    }

    const std::size_t needed = o.method == "three" ? 3 : 4;
    const CsvFile csv = read_csv(o.file, {{CsvKind::Point, true}, {CsvKind::Pose, true}}, "teach frame",
                                 "per row a tool tip point x,y,z in R (mm), or a pose x,y,z,w,p,r (the tool tip pose; "
                                 "a flange pose with --tool)");
    const auto& rows = csv.rows;
    if (rows.size() != needed) {
        fail(ErrorCode::InvalidArgument, o.file, " holds ", rows.size(), " points; the ", o.method,
             "-point method takes exactly ", needed, ": orient origin, +X direction point, +Y direction point",
             needed == 4 ? ", system origin" : "", ", in this order");
    }
    if (tool && csv.kind != CsvKind::Pose) {
        fail(ErrorCode::InvalidArgument, o.file,
             " holds points (3 numbers per row); --tool needs flange poses x,y,z,w,p,r per row");
    }
    std::vector<Eigen::Vector3d> pts;
    for (const auto& r : rows) {
        if (r.values.size() == 3) {
            pts.emplace_back(r.values[0], r.values[1], r.values[2]);
        } else {
            const Pose T = row_pose(r);
            pts.push_back(tool ? (T * *tool).translation() : T.translation());
        }
    }
    const UserFrameFit fit = o.method == "three" ? teach_user_frame_three_point(pts[0], pts[1], pts[2], tol)
                                                 : teach_user_frame_four_point(pts[1], pts[2], pts[0], pts[3], tol);
    static const std::vector<std::string> names = {"Orient Origin Point", "X Direction Point", "Y Direction Point",
                                                   "System Origin"};
    if (!o.report.empty()) {
        std::vector<std::string> labels;
        for (const auto& r : rows) labels.push_back(r.label);
        const std::string written = write_report(
            o.report,
            report::frame_teach_report(pts, fit, report_info("teach frame --method " + o.method, o.file), labels),
            o.force);
        std::cerr << "cellframe: " << printable(written) << "\n";
    }
    if (o.json) {
        const json head = {{"command", "teach frame"}, {"method", o.method}, {"input", o.file}};
        print_json(merge(head, to_json(fit, names, pts)));
        return;
    }
    std::cout << "UFRAME Setup / " << (needed == 3 ? "Three Point" : "Four Point") << "   " << printable(o.file)
              << (tool ? " (flange poses, tool tip through --tool)" : "") << "\n";
    for (std::size_t i = 0; i < pts.size(); ++i) {
        std::string label = names[i];
        if (!rows[i].label.empty()) label += " (" + printable(rows[i].label) + ")";
        std::cout << "  " << pad(label, 30) << point_text(pts[i]) << "\n";
    }
    std::cout << "Result\n";
    std::cout << "  UFRAME  " << xyzwpr_text(fit.base_T_uf.xyzwpr()) << "\n";
    std::cout << "  angle between the taught X and Y directions " << format_number(fit.xy_angle_deg, 2)
              << " deg; X move " << format_number(fit.x_distance_mm) << " mm, Y move "
              << format_number(fit.y_distance_mm) << " mm\n";
    if (needed == 4) {
        std::cout << "  system origin " << format_number(fit.origin_shift_mm) << " mm from the orient origin, "
                  << format_number(fit.origin_height_mm) << " mm off the taught plane (along +Z)\n";
    }
    print_warnings(fit.warnings);
}

void add_tolerance_options(CLI::App& s, ToleranceOptions& t, bool tool) {
    s.add_option("--residual-warn", t.residual_warn_mm, "Warn (LargeResidual) above this residual, mm")
        ->capture_default_str()
        ->type_name("MM")
        ->check(plausible_number(tol::max_length_mm, "mm", "tol::max_length_mm", false));
    if (tool) {
        s.add_option("--min-rotation", t.min_rotation_deg, "Refuse touches rotated less than this apart, deg")
            ->capture_default_str()
            ->type_name("DEG")
            ->check(plausible_number(tol::max_angle_deg, "deg", "tol::max_angle_deg", false));
    }
    s.add_option("--min-move", t.min_move_mm, "Refuse direction points closer than this to their origin, mm")
        ->capture_default_str()
        ->type_name("MM")
        ->check(plausible_number(tol::max_length_mm, "mm", "tol::max_length_mm", false));
}

}  // namespace

void add_teach_commands(CLI::App& app, Action& action) {
    CLI::App* teach = app.add_subcommand("teach", "Teach UTOOL or UFRAME from touches or points in a CSV file");
    teach->require_subcommand(0, 1);
    {
        auto o = std::make_shared<ToolOptions>();
        CLI::App* s = teach->add_subcommand(
            "tool",
            "Teach a tool frame (UTOOL) from flange poses touching one fixed point from different approaches (Eq. "
            "7-8: base_T_flange_i * tcp = the fixed point, for every touch i), "
            "solved by least squares over all touches, with residuals, RMS, max, 1-sigma and warnings. CSV: one flange "
            "pose x,y,z,w,p,r (mm, deg, recorded with UT 0) per row, an optional label first; '#' starts a comment; "
            "an optional header line name,x,y,z,w,p,r; ';'-separated with decimal commas too (P1;1041,17;-129,71;545;"
            "180;0;30), at most 1,000,000 rows (docs/cli.md, CSV files). Example: cellframe teach tool touches.csv "
            "--method points --report tool.html. Six-point methods: the touches, then the orient origin, +X and +Z "
            "(six-xz) or +Y "
            "(six-xy) poses.");
        s->add_option("FILE", o->file, "CSV of flange poses")->required();
        s->add_option("--method", o->method, "points (3 or more touches, default), three (exactly 3), six-xz, six-xy")
            ->capture_default_str()
            ->type_name("METHOD");
        add_tolerance_options(*s, o->tol, true);
        s->add_flag("--json", o->json, "Print JSON");
        s->add_flag("--csv", o->csv,
                    "Print the residual of every touch as CSV (name,rx,ry,rz,residual_mm,deleted_residual_mm,outlier; "
                    "mm in R, full precision)");
        add_report_option(*s, o->report);
        s->add_flag("--force", o->force, "Replace an existing --report file");
        s->callback([&action, o] { action = [o] { run_teach_tool(*o); }; });
    }
    {
        auto o = std::make_shared<FrameOptions>();
        CLI::App* s = teach->add_subcommand(
            "frame",
            "Teach a user frame (UFRAME) in R. three: rows orient origin, +X point, +Y point; four (Eq. 13: Z = X x Y "
            "of the points' directions): orient "
            "origin, +X point, +Y point, system origin; each row a tool tip point x,y,z or a pose x,y,z,w,p,r (the "
            "tool tip pose, or a flange pose with --tool). fit: N >= 3 rows of the point's coordinates in the frame "
            "then measured in R, under the header line name,fx,fy,fz,mx,my,mz (required: 6 numbers could be a pose; "
            "best fit, with residuals). Headers name,x,y,z / name,x,y,z,w,p,r optional; ';'-separated with decimal "
            "commas too (origin;800,5;-250,3;-120,1). Example: cellframe teach frame uf_fit.csv --method fit.");
        s->add_option("FILE", o->file, "CSV of points")->required();
        s->add_option("--method", o->method, "three (default), four, fit")->capture_default_str()->type_name("METHOD");
        s->add_option("--tool", o->tool, "The rows are flange poses; the tool tip is flange * tool (X,Y,Z,W,P,R)")
            ->type_name("X,Y,Z,W,P,R");
        add_tolerance_options(*s, o->tol, false);
        s->add_flag("--json", o->json, "Print JSON");
        add_report_option(*s, o->report);
        s->add_flag("--force", o->force, "Replace an existing --report file");
        s->callback([&action, o] { action = [o] { run_teach_frame(*o); }; });
    }
}

}  // namespace cellframe::cli
