// `cellframe cell align` (docs/cli.md, "Cells and simulation"): the transform between the robot
// bases of two cells from fixture points measured in both (Eq. 22; align_cells of
// cell/cell_transfer.hpp through alignment.hpp, the code `ls transfer --points-a/--points-b` runs),
// with residuals per point and its uncertainty, and how to feed it to `ls transfer`.

#include <cellframe/cell/cell_transfer.hpp>
#include <cellframe/core/format.hpp>
#include <cellframe/core/pose.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "alignment.hpp"
#include "common.hpp"
#include "csv_out.hpp"
#include "json.hpp"
#include "report_output.hpp"

namespace cellframe::cli {

namespace {

struct CellAlignOptions {
    std::string points_a, points_b, report;
    bool json = false, force = false;
    bool csv = false;  ///< --csv: the residual of every point as a table on stdout
};

/// "X,Y,Z,W,P,R" with 15 significant digits: the pose as an option value, close enough to the
/// computed pose that a program written at the 3 decimals of .LS files does not change.
std::string xyzwpr_option_text(const Xyzwpr& v) {
    std::ostringstream os;
    os << std::setprecision(15);
    os << v.x << ',' << v.y << ',' << v.z << ',' << v.w << ',' << v.p << ',' << v.r;
    return os.str();
}

/// [{"name", "residual_mm"}, ...] of a fit of the rows.
json residuals_json(const FrameFit& fit, const std::vector<CsvRow>& rows) {
    json a = json::array();
    const auto names = row_names(rows);
    for (std::size_t i = 0; i < fit.residual_mm.size(); ++i) {
        a.push_back({{"name", names[i]}, {"residual_mm", fit.residual_mm[i]}});
    }
    return a;
}

/// The 1σ figures of an alignment that align_cells estimated noise for: {"translation_sigma_mm" (of
/// base A's origin in B), "rotation_sigma_deg", "centroid_sigma_mm" (at the alignment points)}.
struct Uncertainty {
    double translation_mm = 0.0, rotation_deg = 0.0, centroid_mm = 0.0;
};

Uncertainty uncertainty(const CellAlignment& c) {
    Uncertainty u;
    u.translation_mm = c.transfer_sigma_mm(Eigen::Vector3d::Zero(), c.sigma_mm);
    u.rotation_deg = c.rotation_sigma_deg(c.sigma_mm);
    u.centroid_mm = c.transfer_sigma_mm(c.fixture_in_a.pose * c.fixture_centroid, c.sigma_mm);
    return u;
}

void run_cell_align(const CellAlignOptions& o) {
    refuse_csv_with_json(o.csv, o.json);
    check_report_path(o.report, o.force, {o.points_a, o.points_b});
    const Alignment al = align_from_points(o.points_a, o.points_b, "cell align");
    if (!o.report.empty()) {
        std::vector<report::ResidualSet> sets;
        std::vector<Warning> warnings;
        const auto add = [&](const std::optional<FrameFit>& fit, const std::vector<CsvRow>& rows, std::string title) {
            if (!fit) return;
            sets.push_back(report::residual_set(std::move(title), *fit, row_names(rows)));
            warnings.insert(warnings.end(), fit->warnings.begin(), fit->warnings.end());
        };
        add(al.direct, al.rows_b, "cell B points fitted to cell A's");
        add(al.fit_a, al.rows_a, "fixture in cell A");
        add(al.fit_b, al.rows_b, "fixture in cell B");
        report::ReportInfo info = report_info("cell align", o.points_a + ", " + o.points_b);
        info.facts.emplace_back("alignment", al.method);
        if (al.cells) {
            const Uncertainty u = uncertainty(*al.cells);
            info.facts.emplace_back("1 sigma", "translation " + format_number(u.translation_mm, 4) + " mm, rotation " +
                                                   format_number(u.rotation_deg, 4) + " deg, at the points' centroid " +
                                                   format_number(u.centroid_mm, 4) + " mm");
        }
        const std::string written =
            write_report(o.report, report::alignment_report(al.baseB_T_baseA, sets, warnings, info), o.force);
        std::cerr << "cellframe: " << printable(written) << "\n";
    }
    const std::string option = "--base-b-t-base-a " + xyzwpr_option_text(al.baseB_T_baseA.xyzwpr());
    if (o.csv) {
        // one row per point and fit: "direct" (cell B's points fitted to cell A's), else "a" and "b"
        // (the fixture fitted in each cell)
        std::cout << "name,fit,residual_mm\n";
        const auto rows = [](const FrameFit& fit, const std::vector<CsvRow>& r, const char* which) {
            const auto names = row_names(r);
            for (std::size_t i = 0; i < fit.residual_mm.size(); ++i)
                std::cout << csv_text(names[i]) << "," << which << "," << csv_number(fit.residual_mm[i]) << "\n";
        };
        if (al.direct) {
            rows(*al.direct, al.rows_b, "direct");
        } else {
            rows(*al.fit_a, al.rows_a, "a");
            rows(*al.fit_b, al.rows_b, "b");
        }
        return;
    }
    if (o.json) {
        json j = {{"command", "cell align"}, {"points_a", o.points_a}, {"points_b", o.points_b}};
        j = merge(j, alignment_json(al));
        if (al.direct) {
            j["residuals"] = residuals_json(*al.direct, al.rows_b);
        } else {
            j["residuals_a"] = residuals_json(*al.fit_a, al.rows_a);
            j["residuals_b"] = residuals_json(*al.fit_b, al.rows_b);
        }
        if (al.cells) {
            const Uncertainty u = uncertainty(*al.cells);
            j["uncertainty"] = {{"translation_sigma_mm", u.translation_mm},
                                {"rotation_sigma_deg", u.rotation_deg},
                                {"centroid_sigma_mm", u.centroid_mm}};
        } else {
            j["uncertainty"] = nullptr;
        }
        j["ls_transfer_option"] = option;
        print_json(j);
        return;
    }
    std::cout << "Cell alignment from " << printable(o.points_a) << " (cell A) and " << printable(o.points_b)
              << " (cell B) (Eq. 22: base_B_T_base_A = fixture_B * fixture_A^-1)\n";
    std::cout << "  alignment: " << al.method << (al.paired_by_label && !al.direct ? ", paired by label" : "") << "\n";
    print_alignment_fits(std::cout, al);
    std::cout << "  base_B_T_base_A  " << xyzwpr_text(al.baseB_T_baseA.xyzwpr()) << "\n";
    if (al.cells) {
        const Uncertainty u = uncertainty(*al.cells);
        std::cout << "  measurement noise estimated from the fits: " << format_number(al.cells->sigma_mm, 4)
                  << " mm per coordinate\n";
        std::cout << "  uncertainty (1 sigma): translation " << format_number(u.translation_mm, 4)
                  << " mm (cell A's base origin), rotation " << format_number(u.rotation_deg, 4)
                  << " deg; a point at the alignment points' centroid " << format_number(u.centroid_mm, 4)
                  << " mm (grows away from them)\n";
    } else {
        std::cout << "  uncertainty: not estimated (the two files list different fixture points; list the same "
                     "points in both for it)\n";
    }
    std::cout << "Feed it to ls transfer:\n  cellframe ls transfer PROG.ls " << option
              << " --uframe-a N=X,Y,Z,W,P,R -o PROG_B.ls\n"
                 "  (or save this command's --json output as align.json and pass --alignment align.json)\n";
}

}  // namespace

void add_cell_commands(CLI::App& app, Action& action) {
    CLI::App* cell = app.add_subcommand("cell", "Two real cells: the alignment of their robot bases (chapter §5)");
    auto o = std::make_shared<CellAlignOptions>();
    CLI::App* s = cell->add_subcommand(
        "align",
        "The transform base_B_T_base_A between the robot bases of cell A and cell B from fixture points measured in "
        "both (Eq. 22), with the residual of every point, RMS, max, the measurement noise and the uncertainty, and "
        "the option that feeds it to ls transfer. The same computation as ls transfer --points-a/--points-b.");
    s->add_option("--points-a", o->points_a,
                  "CSV of the alignment points measured in cell A: per row the fixture point and as measured (mm) "
                  "under the header name,fx,fy,fz,mx,my,mz (required: 6 numbers could be a pose), e.g. "
                  "F1,400,0,0,1886.37,-196.47,200; or the measured point x,y,z only. Rows pair with --points-b by "
                  "label when every row of both files has its own label, else by row")
        ->required()
        ->type_name("A.csv");
    s->add_option("--points-b", o->points_b, "The same alignment points measured in cell B (CSV, same layout)")
        ->required()
        ->type_name("B.csv");
    s->add_flag("--json", o->json, "Print JSON (full double precision; ls transfer --alignment reads it back)");
    s->add_flag("--csv", o->csv,
                "Print the residual of every point as CSV (name,fit,residual_mm; fit: direct, or a and b for the "
                "fixture fitted in each cell)");
    add_report_option(*s, o->report);
    s->add_flag("--force", o->force, "Replace an existing --report file");
    s->footer(
        "Lengths mm, angles deg; poses X,Y,Z,W,P,R with FANUC W, P, R. docs/cli.md, \"Cells and simulation\".\n"
        "Example: cellframe cell align --points-a align_a.csv --points-b align_b.csv\n"
        "         cellframe cell align --points-a align_a.csv --points-b align_b.csv --json > align.json\n"
        "         cellframe cell align --points-a align_a.csv --points-b align_b.csv --report align.html\n"
        "         cellframe ls transfer PICK.ls --alignment align.json --uframe-a 1=1500,-300,200,0,0,15 -o "
        "PICK_B.ls");
    s->callback([&action, o] { action = [o] { run_cell_align(*o); }; });
}

}  // namespace cellframe::cli
