#pragma once
/// \file report/reports.hpp
/// The reports a person looks at before running a program (docs/reports.md): one self-contained
/// HTML page (report/html.hpp) per result of the library — an edited program, a taught tool or
/// user frame, a calibration, a vision offset, a cell alignment — with its plots (report/svg.hpp),
/// its tables and its warnings in words. Lengths in mm, angles in degrees. Each function returns
/// the HTML text; writing it is the caller's (fanuc::write_text writes atomically).

#include <cellframe/calibration/calibration.hpp>
#include <cellframe/core/pose.hpp>
#include <cellframe/core/warning.hpp>
#include <cellframe/fanuc/ls.hpp>
#include <cellframe/fanuc/ls_edit.hpp>
#include <cellframe/report/svg.hpp>
#include <cellframe/teach/fit_frame.hpp>
#include <cellframe/teach/teach.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace cellframe::report {

/// What produced a report, shown at its top: a title (empty: the report's own) and facts such as
/// the command line and the input files ("input": "PICK.LS").
struct ReportInfo {
    std::string title;
    std::vector<std::pair<std::string, std::string>> facts;
};

/// The projection of a view of points in space: top (X right, Y up), side (X right, Z up) or
/// front (Y right, Z up), in the frame the points are given in.
enum class View { Top, Side, Front };

/// A frame to draw: its name ("UF 1", "base A") and pose in the frame of the view (mm).
struct NamedFrame {
    std::string name;
    Pose T;
};

/// A view of frames as arrows of their x (vermillion), y (bluish green) and z (blue) axes, each
/// `axis_mm` long (0: a fifth of the frames' extent, at least 50 mm), labelled "name x", ....
/// Equal scale on both axes. Throws as plot_frame.
[[nodiscard]] Plot frame_view(std::string title, std::span<const NamedFrame> frames, View view, double axis_mm = 0.0);

// ---- program edits -----------------------------------------------------------------------------

/// Options of program_edit_report.
struct ProgramEditOptions {
    /// The drawing shows at most this many points per series (every k-th point, in file order, and
    /// the path through those); the page says so. The table always lists every entry.
    std::size_t max_drawn_points = 4000;
    /// The user frame the views show (the points are drawn in its coordinates); nullopt: the UF
    /// of most changed points.
    std::optional<int> uframe;
    /// The edit in words and its value, e.g. {"frame offset P' = O·P in UF 1", O}; shown at the top.
    std::string edit;
    std::optional<Pose> offset;
};

/// A report of an edit of a program (fanuc::shift, tool_shift, transfer, compensate, ...): the
/// program's points before and after in top and side views in the user frame's coordinates, with
/// its axes at its origin; the motion path in the order of the motion instructions; the points
/// that did not move, counted by reason (joint, not selected / other UF, untaught, ...); and a
/// table of every entry of `report` (point, group, status, UF, UT, X..R before and after, how far
/// the point moved in mm, the reason). `edited` is the program after the edit (the points that did
/// not move are read from it, the values before from `report`). Throws Error(InvalidArgument) for
/// max_drawn_points == 0, and as render_svg.
[[nodiscard]] std::string program_edit_report(const fanuc::Program& edited, const fanuc::EditReport& report,
                                              const ReportInfo& info, const ProgramEditOptions& options = {});

// ---- teaching ------------------------------------------------------------------------------------

/// A report of a TCP (UTOOL) taught from touches (teach_tool_points, _three_point, _six_point):
/// the flange positions, the tool tips and the fitted reference point in top and side views of R,
/// the residual of each touch against tolerances.residual_warn_mm as bars, σ and the TCP's 1σ,
/// the warnings in words and a table of the touches. `names` (optional, else "touch 1", ...)
/// name the touches. Throws Error(SizeMismatch) when touches, fit.touches and a non-empty names
/// differ in length.
[[nodiscard]] std::string tool_teach_report(std::span<const Pose> base_T_flange, const ToolFit& fit,
                                            const TeachTolerances& tolerances, const ReportInfo& info,
                                            std::span<const std::string> names = {});

/// A report of a user frame taught from three or four points (teach_user_frame_three_point /
/// _four_point): the points and the frame's axes in top and side views of R, the distances and
/// the angle between the taught directions, the warnings. `base_p_points` in the order of the
/// pendant's setup screen (three: orient origin, +X, +Y; four: orient origin, +X, +Y, system origin). Throws
/// Error(SizeMismatch) when a non-empty names differs in length from the points.
[[nodiscard]] std::string frame_teach_report(std::span<const Eigen::Vector3d> base_p_points, const UserFrameFit& fit,
                                             const ReportInfo& info, std::span<const std::string> names = {});

/// A report of a user frame fitted to N points (fit_frame: frame points known in the frame,
/// measured in R): the measured points and the frame in two views, the residual per point against
/// options.residual_warn_mm, RMS and max, the warnings and a table. Throws Error(SizeMismatch) when
/// the lists differ in length.
[[nodiscard]] std::string frame_fit_report(std::span<const Eigen::Vector3d> frame_points,
                                           std::span<const Eigen::Vector3d> base_p_measured, const FrameFit& fit,
                                           const FitFrameOptions& options, const ReportInfo& info,
                                           std::span<const std::string> names = {});

// ---- calibration -----------------------------------------------------------------------------

/// Validation poses measured apart from the calibration poses (calibration::evaluate).
struct ValidationSet {
    std::vector<std::string> names;       ///< one per pose (empty: "validation 1", ...)
    std::optional<AccuracyStats> before;  ///< with the nominal model, when known
    AccuracyStats after;                  ///< with the identified model
};

/// A report of a robot calibration: the error per calibration pose before (nominal model) and
/// after, as bars sorted by the error before; histograms of both; the validation poses apart
/// (when given); the parameters with nominal, identified value and 1σ, flagging the
/// unidentifiable and the not excited; the correlation matrix of the identified parameters as a
/// heat map; the observability indices of the pose set; the warnings in words. `pose_names`
/// (optional) name the poses. Throws Error(SizeMismatch) when a non-empty pose_names differs
/// from the number of poses, or the validation's names from its errors.
[[nodiscard]] std::string calibration_report(const Calibration& calibration, const ReportInfo& info,
                                             std::span<const std::string> pose_names = {},
                                             const std::optional<ValidationSet>& validation = std::nullopt);

// ---- vision and cell alignment -------------------------------------------------------------------

/// Residuals of points of a fit (grid dots, fixture points), for offset_report and
/// alignment_report.
struct ResidualSet {
    std::string title;                       ///< e.g. "fixture in cell A"
    std::vector<std::string> names;          ///< one per point
    std::vector<Eigen::Vector3d> residuals;  ///< measured − fitted, mm
    double warn_mm = 0.5;                    ///< the limit drawn on the bars
};

/// The residual set of a FrameFit (names: "point 1", ... when empty).
[[nodiscard]] ResidualSet residual_set(std::string title, const FrameFit& fit, std::vector<std::string> names = {},
                                       double warn_mm = 0.5);

/// A report of an offset (a vision offset, a frame correction): its value (X..R, mm and deg,
/// and as a translation length and a rotation angle), the frames in top and side views of the
/// frame the offset applies in (`frames`: e.g. the reference part, the found part, the frame
/// itself), the residuals of the points it was found from (bars against their limit, a table),
/// and the warnings. `applies_in` says in words where the offset applies and how ("in UF_cal, P' =
/// O·P"). Throws as render_svg.
[[nodiscard]] std::string offset_report(const Pose& offset, std::string_view applies_in,
                                        std::span<const NamedFrame> frames, std::span<const ResidualSet> residuals,
                                        const std::vector<Warning>& warnings, const ReportInfo& info);

/// A report of the alignment of two cells (align_cells, Eq. 22): baseB_T_baseA as a frame drawing
/// (cell B's base and cell A's base in B, in top and side views), its value, and the residuals
/// of the fixture points of each fit; `sigma` facts (e.g. {"transfer 1σ at the points", "0.02
/// mm"}) are listed. Throws as render_svg.
[[nodiscard]] std::string alignment_report(const Pose& baseB_T_baseA, std::span<const ResidualSet> residuals,
                                           const std::vector<Warning>& warnings, const ReportInfo& info);

}  // namespace cellframe::report
