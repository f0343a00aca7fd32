// Teaching (include/cellframe/teach/teach.hpp, fit_frame.hpp): cellframe.fit_frame, the TCP
// (UTOOL) and user frame (UFRAME) methods, their options and results, and cellframe.Warning.

#include <cellframe/core/warning.hpp>
#include <cellframe/teach/fit_frame.hpp>
#include <cellframe/teach/teach.hpp>

#include <pybind11/stl.h>

#include <string>

#include "bind_apps.hpp"
#include "convert.hpp"

namespace cellframe::python {

namespace {

std::string warning_repr(const Warning& w) {
    return "Warning(" + std::string(to_string(w.kind)) + ": " + w.message + ")";
}

void bind_warning(py::module_& m) {
    if (!is_registered<WarningKind>()) {
        py::enum_<WarningKind>(m, "WarningKind", "What kind of non-fatal finding a Warning reports.")
            .value("PoorCondition", WarningKind::PoorCondition,
                   "teaching: the touches determine some TCP component much worse than others")
            .value("LargeResidual", WarningKind::LargeResidual,
                   "an input misses the fit by more than its warning limit")
            .value("Outlier", WarningKind::Outlier, "an input inconsistent with the others")
            .value("NotPerpendicular", WarningKind::NotPerpendicular, "teaching: taught directions far from 90° apart")
            .value("RotatedDirectionPose", WarningKind::RotatedDirectionPose,
                   "six-point teaching: a direction pose is not a pure translation")
            .value("ExactFit", WarningKind::ExactFit, "as many inputs as unknowns: the residuals say nothing")
            .value("NotExcited", WarningKind::NotExcited,
                   "calibration: the poses do not excite some parameters; they were kept at nominal")
            .value("BeyondLimits", WarningKind::BeyondLimits, "an input pose with joints beyond the robot's limits");
    }
    if (!is_registered<Warning>()) {
        py::class_<Warning>(m, "Warning",
                            "A non-fatal finding of a fit, a calibration or a plan, as data: .kind (WarningKind) and "
                            ".message, a sentence with what was found, the limit and what to do.")
            .def_readonly("kind", &Warning::kind)
            .def_readonly("message", &Warning::message)
            .def("__eq__", [](const Warning& a, const Warning& b) { return a == b; })
            .def("__str__", [](const Warning& w) { return w.message; })
            .def("__repr__", &warning_repr);
    }
}

}  // namespace

void bind_apps_teach(py::module_& m) {
    bind_warning(m);

    // ---- fit_frame ----------------------------------------------------------------------------
    py::class_<FitFrameOptions>(m, "FitFrameOptions",
                                "Limits of fit_frame, as keywords: FitFrameOptions(min_spread_mm=1.0, "
                                "residual_warn_mm=0.5). A limit of 0 switches the check off down to a hard floor.")
        .def(py::init([](const py::kwargs& kw) { return options_from_kwargs<FitFrameOptions>(kw, "FitFrameOptions"); }))
        .def("__repr__", [](const FitFrameOptions& o) { return options_repr(o, "FitFrameOptions"); })
        .def_readwrite("min_spread_mm", &FitFrameOptions::min_spread_mm,
                       "each point set must spread at least this (rms, mm) about its centroid and off its best-fit "
                       "line")
        .def_readwrite("residual_warn_mm", &FitFrameOptions::residual_warn_mm,
                       "a LargeResidual warning for a point whose residual exceeds this (mm)");

    py::class_<FrameFit>(m, "FrameFit", "Result of fit_frame: the best-fit rigid transform and its quality.")
        .def_readonly("pose", &FrameFit::pose, "measured_T_frame: measured ≈ pose @ frame_point")
        .def_property_readonly(
            "residuals", [](const FrameFit& f) { return np_rows3(f.residuals); },
            "measured − pose @ frame per point, in the measured frame (mm), numpy (N, 3)")
        .def_property_readonly(
            "residual_mm", [](const FrameFit& f) { return np_values(f.residual_mm); },
            "|residuals[i]| (mm), numpy (N,)")
        .def_readonly("rms_mm", &FrameFit::rms_mm, "sqrt(mean |r_i|²), mm")
        .def_readonly("max_mm", &FrameFit::max_mm, "max |r_i|, mm")
        .def_property_readonly(
            "frame_spread_mm", [](const FrameFit& f) { return np_vec3(f.frame_spread_mm); },
            "rms extent of the frame points along their principal axes, largest first (mm)")
        .def_readonly("warnings", &FrameFit::warnings, "list of Warning (LargeResidual)");

    m.def(
        "fit_frame",
        [](const ArrayLike& frame_points, const ArrayLike& measured_points, const FitFrameOptions& options) {
            const auto f = points3(frame_points, "frame_points");
            const auto g = points3(measured_points, "measured_points");
            return fit_frame(f, g, options);
        },
        py::arg("frame_points"), py::arg("measured_points"), py::arg("options") = FitFrameOptions{},
        "Best-fit rigid transform measured_T_frame between corresponding point sets, (N, 3) arrays in mm: "
        "frame_points known in the frame (fixture features, calibration points), measured_points the same features "
        "measured in another frame (e.g. R). Minimises Σ|measured_i − (R·frame_i + t)|² (Kabsch/Umeyama, no scale, "
        "never a reflection). Returns a FrameFit (pose, residuals, rms_mm, max_mm, frame_spread_mm, warnings). "
        "Raises cellframe.Error: SizeMismatch (sets of different sizes or shapes), TooFewInputs (< 3 points), "
        "NonFinite, OutOfRange (beyond 1 km), CoincidentPoints, CollinearPoints (either set), InvalidArgument "
        "(bad options).");

    // ---- TCP teaching -----------------------------------------------------------------------------
    py::class_<TeachTolerances>(m, "TeachTolerances",
                                "Limits of the teaching functions, as keywords: TeachTolerances(min_rotation_deg=30, "
                                "...). A limit of 0 switches the check off down to a hard floor.")
        .def(py::init([](const py::kwargs& kw) { return options_from_kwargs<TeachTolerances>(kw, "TeachTolerances"); }))
        .def("__repr__", [](const TeachTolerances& o) { return options_repr(o, "TeachTolerances"); })
        .def_readwrite("min_rotation_deg", &TeachTolerances::min_rotation_deg,
                       "touches: the largest relative rotation between two touch poses must reach this (deg)")
        .def_readwrite("min_axis_spread_deg", &TeachTolerances::min_axis_spread_deg,
                       "touches: rotation spread perpendicular to the weakest direction must reach this (deg)")
        .def_readwrite("condition_warn", &TeachTolerances::condition_warn,
                       "touches: PoorCondition warning above this condition number of the TCP design")
        .def_readwrite("residual_warn_mm", &TeachTolerances::residual_warn_mm,
                       "LargeResidual warning for a touch or point missing by more than this (mm)")
        .def_readwrite("outlier_probability", &TeachTolerances::outlier_probability,
                       "touches (N ≥ 4): leave-one-out F-test probability below which a touch is an outlier")
        .def_readwrite("outlier_min_mm", &TeachTolerances::outlier_min_mm,
                       "touches: the leave-one-out prediction error must also exceed this (mm) for an outlier flag")
        .def_readwrite("min_move_mm", &TeachTolerances::min_move_mm,
                       "taught points: the smallest distance between two points that define a direction (mm)")
        .def_readwrite("min_direction_angle_deg", &TeachTolerances::min_direction_angle_deg,
                       "taught points: the smallest angle between the two taught directions (deg)")
        .def_readwrite("perpendicular_warn_deg", &TeachTolerances::perpendicular_warn_deg,
                       "taught points: NotPerpendicular warning beyond this deviation from 90° (deg)")
        .def_readwrite("translation_only_warn_deg", &TeachTolerances::translation_only_warn_deg,
                       "six-point: RotatedDirectionPose warning above this rotation of a direction pose (deg)");

    py::class_<TouchResidual>(m, "TouchResidual", "Fit quality of one touch of a TCP fit.")
        .def_property_readonly(
            "base_r_mm", [](const TouchResidual& t) { return np_vec3(t.base_r_mm); },
            "tool tip minus reference point at this touch, in R (mm)")
        .def_readonly("residual_mm", &TouchResidual::residual_mm, "|base_r_mm|, mm")
        .def_readonly("deleted_residual_mm", &TouchResidual::deleted_residual_mm,
                      "leave-one-out prediction error (mm); None with fewer than 4 touches or an essential touch")
        .def_readonly("loo_f_statistic", &TouchResidual::loo_f_statistic,
                      "leave-one-out F statistic with (3, 3N−9) degrees of freedom, or None")
        .def_readonly("outlier", &TouchResidual::outlier, "True when the leave-one-out test rejects this touch");

    py::enum_<SixPointMethod>(m, "SixPointMethod",
                              "Which second direction the six-point method teaches after +X (pendant: Six Point (XZ) / "
                              "(XY)).")
        .value("XZ", SixPointMethod::XZ, "the sixth pose is a +Z direction point")
        .value("XY", SixPointMethod::XY, "the sixth pose is a +Y direction point");

    py::class_<ToolOrientationFit>(m, "ToolOrientationFit", "Orientation part of a six-point tool fit.")
        .def_readonly("method", &ToolOrientationFit::method)
        .def_readonly("direction_angle_deg", &ToolOrientationFit::direction_angle_deg,
                      "angle between the taught +X and second directions (deg)")
        .def_readonly("x_move_mm", &ToolOrientationFit::x_move_mm, "tool-tip distance orient origin → +X point (mm)")
        .def_readonly("second_move_mm", &ToolOrientationFit::second_move_mm,
                      "tool-tip distance orient origin → +Z (XZ) or +Y (XY) point (mm)")
        .def_property_readonly("base_p_orient_origin",
                               [](const ToolOrientationFit& o) { return np_vec3(o.base_p_orient_origin); })
        .def_property_readonly("base_p_x_point", [](const ToolOrientationFit& o) { return np_vec3(o.base_p_x_point); })
        .def_property_readonly("base_p_second_point",
                               [](const ToolOrientationFit& o) { return np_vec3(o.base_p_second_point); });

    py::class_<ToolFit>(m, "ToolFit",
                        "Result of a TCP (UTOOL) fit from touches of one reference point: the tool frame, the "
                        "reference point, residuals per touch, rms/max, σ, covariances, observability and warnings.")
        .def_readonly("flange_T_tool", &ToolFit::flange_T_tool,
                      "the taught tool frame (three-/N-point: identity rotation; six-point: taught orientation)")
        .def_property_readonly(
            "tcp_mm", [](const ToolFit& f) { return np_vec3(f.flange_T_tool.translation()); },
            "the TCP, flange_T_tool.translation (mm), numpy (3,)")
        .def_property_readonly(
            "base_p_reference", [](const ToolFit& f) { return np_vec3(f.base_p_reference); },
            "the touched reference point in R (mm)")
        .def_readonly("touches", &ToolFit::touches, "list of TouchResidual, in input order")
        .def_property_readonly(
            "residual_mm",
            [](const ToolFit& f) {
                std::vector<double> r;
                for (const auto& t : f.touches) r.push_back(t.residual_mm);
                return np_values(r);
            },
            "|residual| per touch (mm), numpy (N,)")
        .def_property_readonly(
            "residuals",
            [](const ToolFit& f) {
                std::vector<Eigen::Vector3d> r;
                for (const auto& t : f.touches) r.push_back(t.base_r_mm);
                return np_rows3(r);
            },
            "tool tip minus reference point per touch, in R (mm), numpy (N, 3)")
        .def_readonly("rms_mm", &ToolFit::rms_mm, "sqrt(mean |r_i|²) over the touches, mm")
        .def_readonly("max_mm", &ToolFit::max_mm, "max |r_i|, mm")
        .def_readonly("sigma_mm", &ToolFit::sigma_mm, "estimated noise per coordinate, sqrt(Σ|r_i|² / dof), mm")
        .def_readonly("dof", &ToolFit::dof, "degrees of freedom of the residuals, 3N − 6")
        .def_property_readonly(
            "tcp_covariance_mm2", [](const ToolFit& f) { return np_matrix<3>(f.tcp_covariance_mm2); },
            "covariance of the TCP (flange frame, mm²), numpy (3, 3)")
        .def_property_readonly(
            "tcp_sigma_mm", [](const ToolFit& f) { return np_vec3(f.tcp_sigma_mm); },
            "1σ of the TCP along the flange x, y, z (mm)")
        .def_property_readonly(
            "reference_covariance_mm2", [](const ToolFit& f) { return np_matrix<3>(f.reference_covariance_mm2); },
            "covariance of the reference point (R, mm²), numpy (3, 3)")
        .def_property_readonly(
            "reference_sigma_mm", [](const ToolFit& f) { return np_vec3(f.reference_sigma_mm); },
            "1σ of the reference point along R's x, y, z (mm)")
        .def_readonly("condition_number", &ToolFit::condition_number, "condition number of the TCP design")
        .def_readonly("max_relative_rotation_deg", &ToolFit::max_relative_rotation_deg,
                      "largest relative rotation between two touches (deg)")
        .def_readonly("weakest_rotation_deg", &ToolFit::weakest_rotation_deg,
                      "rotation spread about the best-determined axes for the weakest TCP direction (deg)")
        .def_property_readonly(
            "weakest_axis_flange", [](const ToolFit& f) { return np_vec3(f.weakest_axis_flange); },
            "the weakest-determined TCP direction, a unit vector in the flange frame")
        .def_readonly("orientation", &ToolFit::orientation, "ToolOrientationFit (six-point only), else None")
        .def_readonly("warnings", &ToolFit::warnings, "list of Warning (PoorCondition, LargeResidual, Outlier, ...)");

    py::class_<UserFrameFit>(m, "UserFrameFit", "Result of a user-frame (UFRAME) teach from three or four points.")
        .def_readonly("base_T_uf", &UserFrameFit::base_T_uf, "the taught user frame in R")
        .def_readonly("xy_angle_deg", &UserFrameFit::xy_angle_deg,
                      "angle between the taught X and Y directions before orthogonalisation (deg)")
        .def_readonly("x_distance_mm", &UserFrameFit::x_distance_mm, "orient origin → +X point (mm)")
        .def_readonly("y_distance_mm", &UserFrameFit::y_distance_mm, "orient origin → +Y point (mm)")
        .def_readonly("origin_height_mm", &UserFrameFit::origin_height_mm,
                      "four-point: signed distance of the system origin from the taught plane along +Z (mm)")
        .def_readonly("origin_shift_mm", &UserFrameFit::origin_shift_mm,
                      "four-point: distance orient origin → system origin (mm)")
        .def_readonly("warnings", &UserFrameFit::warnings, "list of Warning (NotPerpendicular)");

    m.def(
        "teach_tool_points",
        [](const ArrayLike& touches, const TeachTolerances& tolerances) {
            return teach_tool_points(poses_from(touches, "touches"), tolerances);
        },
        py::arg("touches"), py::arg("tolerances") = TeachTolerances{},
        "Least-squares TCP from N ≥ 3 touches of one fixed reference point (chapter Eq. 7–8 generalised to N). "
        "touches: flange poses base_T_flange as a list of Pose, an (N, 6) xyzwpr array (mm, deg) or an (N, 4, 4) "
        "array. Returns a ToolFit (flange_T_tool with identity rotation, base_p_reference, residuals, rms/max, σ, "
        "covariances, leave-one-out outlier flags, warnings). Raises cellframe.Error: TooFewInputs (< 3), NonFinite, "
        "OutOfRange, InsufficientRotation (no two touches rotated min_rotation_deg apart), Unobservable (all "
        "rotations about one axis), InvalidArgument (bad tolerances), SizeMismatch/NotRigid (bad arrays).");
    m.def("teach_tool_three_point", &teach_tool_three_point, py::arg("t1"), py::arg("t2"), py::arg("t3"),
          py::arg("tolerances") = TeachTolerances{},
          "UTOOL three-point method (chapter Eq. 7–8): three flange poses base_T_flange with the tool tip on the same "
          "reference point. As teach_tool_points (same result, same errors).");
    m.def(
        "teach_tool_six_point",
        [](const ArrayLike& touches, const Pose& orient_origin, const Pose& x_point, const Pose& second_point,
           SixPointMethod method, const TeachTolerances& tolerances) {
            return teach_tool_six_point(poses_from(touches, "touches"), orient_origin, x_point, second_point, method,
                                        tolerances);
        },
        py::arg("touches"), py::arg("orient_origin"), py::arg("x_point"), py::arg("second_point"),
        py::arg("method") = SixPointMethod::XZ, py::arg("tolerances") = TeachTolerances{},
        "UTOOL six-point method: the touches (≥ 3 flange poses) give the TCP; the orient-origin, +X and second (+Z "
        "for XZ, +Y for XY) flange poses, taught by pure translation, give the orientation (X kept exactly, the "
        "second axis orthogonalised). Returns a ToolFit with .orientation. Raises as teach_tool_points, plus "
        "CoincidentPoints (a move shorter than min_move_mm) and CollinearPoints (directions near parallel).");
    m.def(
        "teach_user_frame_three_point",
        [](const ArrayLike& origin, const ArrayLike& x_point, const ArrayLike& y_point,
           const TeachTolerances& tolerances) {
            return teach_user_frame_three_point(vector3(origin, "origin"), vector3(x_point, "x_point"),
                                                vector3(y_point, "y_point"), tolerances);
        },
        py::arg("origin"), py::arg("x_point"), py::arg("y_point"), py::arg("tolerances") = TeachTolerances{},
        "UFRAME three-point method: orient origin, a point on +X and a point on the +Y side of the XY plane, tool "
        "tip positions in R (mm). X = unit(x − origin), Y = (y − origin) orthogonalised against X, Z = X × Y. "
        "Returns a UserFrameFit. Raises cellframe.Error: NonFinite, OutOfRange, CoincidentPoints (a point closer "
        "than min_move_mm to the origin), CollinearPoints, InvalidArgument (bad tolerances), SizeMismatch.");
    m.def(
        "teach_user_frame_four_point",
        [](const ArrayLike& x_point, const ArrayLike& y_point, const ArrayLike& orient_origin,
           const ArrayLike& system_origin, const TeachTolerances& tolerances) {
            return teach_user_frame_four_point(vector3(x_point, "x_point"), vector3(y_point, "y_point"),
                                               vector3(orient_origin, "orient_origin"),
                                               vector3(system_origin, "system_origin"), tolerances);
        },
        py::arg("x_point"), py::arg("y_point"), py::arg("orient_origin"), py::arg("system_origin"),
        py::arg("tolerances") = TeachTolerances{},
        "UFRAME four-point method (chapter Eq. 13): P1 = +X point, P2 = +Y point, P3 = orient origin, P4 = system "
        "origin (tool tip positions in R, mm). Axes as three-point from P3, origin = P4. Returns a UserFrameFit "
        "(with origin_height_mm, origin_shift_mm). Raises as teach_user_frame_three_point.");
}

}  // namespace cellframe::python
