// cellframe.report: the self-contained HTML reports of include/cellframe/report/reports.hpp
// (docs/reports.md), the same pages the CLI's --report writes, as text to save or embed.

#include <cellframe/calibration/calibration.hpp>
#include <cellframe/fanuc/ls.hpp>
#include <cellframe/fanuc/ls_edit.hpp>
#include <cellframe/report/reports.hpp>
#include <cellframe/teach/fit_frame.hpp>
#include <cellframe/teach/teach.hpp>

#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bind_apps.hpp"
#include "convert.hpp"

namespace cellframe::python {

namespace {

using Facts = std::vector<std::pair<std::string, std::string>>;
/// A fit's residuals to show: (title, FrameFit) or (title, FrameFit, names).
using Fits = std::vector<py::tuple>;

report::ReportInfo info_of(const std::string& title, const std::optional<Facts>& facts) {
    report::ReportInfo info;
    info.title = title;
    if (facts) info.facts = *facts;
    return info;
}

std::vector<report::ResidualSet> residual_sets(const Fits& fits) {
    std::vector<report::ResidualSet> out;
    for (std::size_t i = 0; i < fits.size(); ++i) {
        const py::tuple& t = fits[i];
        if (t.size() != 2 && t.size() != 3) {
            throw Error(ErrorCode::InvalidArgument, "fits[" + std::to_string(i) +
                                                        "]: expected (title, FrameFit) or (title, FrameFit, names), "
                                                        "found a tuple of " +
                                                        std::to_string(t.size()));
        }
        std::vector<std::string> names;
        if (t.size() == 3 && !t[2].is_none()) names = t[2].cast<std::vector<std::string>>();
        out.push_back(report::residual_set(t[0].cast<std::string>(), t[1].cast<FrameFit>(), names));
    }
    return out;
}

std::vector<std::string> names_of(const std::optional<std::vector<std::string>>& names) {
    return names ? *names : std::vector<std::string>{};
}

}  // namespace

void bind_apps_report(py::module_& m) {
    py::module_ r = m.def_submodule(
        "report",
        "Self-contained HTML reports (inline SVG and CSS, no script, nothing fetched): the pages of the CLI's "
        "--report, as text (docs/reports.md). Save with open(path, 'w', encoding='utf-8').write(html).");
    r.def(
        "program_edit_report",
        [](const fanuc::Program& edited, const fanuc::EditReport& rep, const std::string& title,
           const std::optional<Facts>& facts, std::optional<int> uframe, const std::string& edit,
           const std::optional<Pose>& offset, std::size_t max_drawn_points) {
            report::ProgramEditOptions o;
            o.uframe = uframe;
            o.edit = edit;
            o.offset = offset;
            o.max_drawn_points = max_drawn_points;
            return report::program_edit_report(edited, rep, info_of(title, facts), o);
        },
        py::arg("edited"), py::arg("report"), py::arg("title") = "", py::arg("facts") = py::none(),
        py::arg("uframe") = py::none(), py::arg("edit") = "", py::arg("offset") = py::none(),
        py::arg("max_drawn_points") = 4000,
        "The report of an edit (fanuc.shift, tool_shift, transfer, ...): the points before and after in top and side "
        "views of the UF (`uframe`, default: that of most changed points), the motion path, the points that did not "
        "move and why, a table of every entry. `edited` is the program after the edit, `report` the edit's "
        "EditReport; `facts`: [(name, value), ...] shown at the top.");
    r.def(
        "tool_teach_report",
        [](const py::handle& touches, const ToolFit& fit, const TeachTolerances& tol, const std::string& title,
           const std::optional<Facts>& facts, const std::optional<std::vector<std::string>>& names) {
            const std::vector<Pose> poses = poses_from(touches, "touches");
            const std::vector<std::string> n = names_of(names);
            return report::tool_teach_report(poses, fit, tol, info_of(title, facts), n);
        },
        py::arg("touches"), py::arg("fit"), py::arg("tolerances") = TeachTolerances{}, py::arg("title") = "",
        py::arg("facts") = py::none(), py::arg("names") = py::none(),
        "The report of a TCP taught from touches (the flange poses the fit used, as for teach_tool_points): the "
        "touches, tool tips and reference point in two views, each touch's residual against the tolerance, σ, the "
        "warnings.");
    r.def(
        "frame_teach_report",
        [](const py::handle& points, const UserFrameFit& fit, const std::string& title,
           const std::optional<Facts>& facts, const std::optional<std::vector<std::string>>& names) {
            const std::vector<Eigen::Vector3d> p = points3(points, "points");
            const std::vector<std::string> n = names_of(names);
            return report::frame_teach_report(p, fit, info_of(title, facts), n);
        },
        py::arg("points"), py::arg("fit"), py::arg("title") = "", py::arg("facts") = py::none(),
        py::arg("names") = py::none(),
        "The report of a user frame taught from 3 or 4 points (orient origin, +X, +Y[, system origin]).");
    r.def(
        "frame_fit_report",
        [](const py::handle& frame_points, const py::handle& measured, const FrameFit& fit,
           const FitFrameOptions& options, const std::string& title, const std::optional<Facts>& facts,
           const std::optional<std::vector<std::string>>& names) {
            const std::vector<Eigen::Vector3d> a = points3(frame_points, "frame_points");
            const std::vector<Eigen::Vector3d> b = points3(measured, "measured");
            const std::vector<std::string> n = names_of(names);
            return report::frame_fit_report(a, b, fit, options, info_of(title, facts), n);
        },
        py::arg("frame_points"), py::arg("measured"), py::arg("fit"), py::arg("options") = FitFrameOptions{},
        py::arg("title") = "", py::arg("facts") = py::none(), py::arg("names") = py::none(),
        "The report of fit_frame: the measured points and the frame in two views, the residual per point.");
    r.def(
        "calibration_report",
        [](const Calibration& cal, const std::string& title, const std::optional<Facts>& facts,
           const std::optional<std::vector<std::string>>& pose_names) {
            const std::vector<std::string> n = names_of(pose_names);
            return report::calibration_report(cal, info_of(title, facts), n);
        },
        py::arg("calibration"), py::arg("title") = "", py::arg("facts") = py::none(),
        py::arg("pose_names") = py::none(),
        "The report of a calibration: error per pose before and after (sorted bars), histograms, the parameters "
        "with σ (unidentifiable and not excited flagged), the correlation heat map, the observability indices.");
    r.def(
        "alignment_report",
        [](const Pose& baseB_T_baseA, const Fits& fits, const std::vector<Warning>& warnings, const std::string& title,
           const std::optional<Facts>& facts) {
            const std::vector<report::ResidualSet> sets = residual_sets(fits);
            return report::alignment_report(baseB_T_baseA, sets, warnings, info_of(title, facts));
        },
        py::arg("baseB_T_baseA"), py::arg("fits") = Fits{}, py::arg("warnings") = std::vector<Warning>{},
        py::arg("title") = "", py::arg("facts") = py::none(),
        "The report of a cell alignment (Eq. 22): base A in cell B as a frame drawing, its value, and the residuals "
        "of the fits given as [(title, FrameFit[, names]), ...].");
    r.def(
        "offset_report",
        [](const Pose& offset, const std::string& applies_in, const std::vector<std::pair<std::string, Pose>>& frames,
           const Fits& fits, const std::vector<Warning>& warnings, const std::string& title,
           const std::optional<Facts>& facts) {
            std::vector<report::NamedFrame> f;
            for (const auto& [name, T] : frames) f.push_back({name, T});
            const std::vector<report::ResidualSet> sets = residual_sets(fits);
            return report::offset_report(offset, applies_in, f, sets, warnings, info_of(title, facts));
        },
        py::arg("offset"), py::arg("applies_in"), py::arg("frames") = std::vector<std::pair<std::string, Pose>>{},
        py::arg("fits") = Fits{}, py::arg("warnings") = std::vector<Warning>{}, py::arg("title") = "",
        py::arg("facts") = py::none(),
        "The report of an offset (a vision offset, a frame correction): its value, the frames [(name, Pose), ...] "
        "in two views, the residuals of the fits it came from.");
}

}  // namespace cellframe::python
