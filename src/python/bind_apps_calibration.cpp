// Calibration (include/cellframe/calibration/*.hpp): the DH chain it identifies, identification from
// tracker positions or cable lengths (measurements as numpy arrays), results with the parameters as
// records, pose planning, compensation, calibrated frames and robot A → robot B.

#include <cellframe/calibration/calibrated_frames.hpp>
#include <cellframe/calibration/calibration.hpp>
#include <cellframe/calibration/compensation.hpp>
#include <cellframe/calibration/pose_planning.hpp>
#include <cellframe/calibration/robot_transfer.hpp>
#include <cellframe/kinematics/dh_chain.hpp>

#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "bind_apps.hpp"
#include "convert.hpp"

namespace cellframe::python {

namespace {

void bind_dh_chain(py::module_& m) {
    if (!is_registered<DhConvention>()) {
        py::enum_<DhConvention>(m, "DhConvention", "Standard (DH 1955, Paul) or Modified (Craig 1986) DH.")
            .value("Standard", DhConvention::Standard)
            .value("Modified", DhConvention::Modified);
    }
    if (!is_registered<DhJoint>()) {
        py::class_<DhJoint>(m, "DhJoint", "The parameters of one joint of a DH chain (mm, deg).")
            .def(py::init([](const py::kwargs& kw) { return options_from_kwargs<DhJoint>(kw, "DhJoint"); }))
            .def("__repr__", [](const DhJoint& o) { return options_repr(o, "DhJoint"); })
            .def_readwrite("a_mm", &DhJoint::a_mm)
            .def_readwrite("alpha_deg", &DhJoint::alpha_deg)
            .def_readwrite("d_mm", &DhJoint::d_mm)
            .def_readwrite("theta_offset_deg", &DhJoint::theta_offset_deg)
            .def_readwrite("beta_deg", &DhJoint::beta_deg, "Hayati's parallel-axis rotation about y")
            .def_readwrite("direction", &DhJoint::direction, "+1 or -1");
    }
    if (!is_registered<DhChain>()) {
        py::class_<DhChain>(m, "DhChain",
                            "A serial chain of revolute joints: base_T_flange = base_T_chain · Π ^{i-1}T_i(θ_i) · "
                            "last_T_flange; θ_i = direction·u_i + theta_offset_deg (u3 = J3 + J2 when coupled).")
            .def(py::init<>())
            .def_readwrite("convention", &DhChain::convention)
            .def_readwrite("joints", &DhChain::joints, "list of DhJoint (a copy: assign the whole list to change it)")
            .def_readwrite("base_T_chain", &DhChain::base_T_chain)
            .def_readwrite("last_T_flange", &DhChain::last_T_flange)
            .def_readwrite("j2_j3_coupled", &DhChain::j2_j3_coupled)
            .def(
                "forward",
                [](const DhChain& c, const ArrayLike& q) {
                    const std::vector<double> v = values1(q, "joints_deg", "a joint value in degrees");
                    return forward(c, v);
                },
                py::arg("joints_deg"),
                "Forward kinematics (Eq. 4 with the joint parameters explicit): base_T_flange for joint values as "
                "the controller shows them. Raises SizeMismatch, InvalidArgument, NonFinite.")
            .def(
                "link_frames",
                [](const DhChain& c, const ArrayLike& q) {
                    const std::vector<double> v = values1(q, "joints_deg", "a joint value in degrees");
                    return link_frames(c, v);
                },
                py::arg("joints_deg"), "Every frame base_T_link_i (i = 1..n), then base_T_flange.");
    }
    if (!py::hasattr(m, "dh_chain_of")) {
        m.def("dh_chain_of", &dh_chain_of, py::arg("robot"), py::arg("convention") = DhConvention::Modified,
              "The DH chain of a robot (same arm, joint conventions and base frame).");
    }
}

std::string parameter_repr(const CalibrationParameter& p) {
    return "CalibrationParameter('" + p.name + "', value=" + std::to_string(p.value) +
           ", std_dev=" + std::to_string(p.std_dev) + ", " + std::string(to_string(p.status)) + ")";
}

/// Either position measurements (device_p) or cable lengths (lengths_mm), never both or neither.
enum class Given { Positions, Lengths };
Given which_measurements(const ArrayLike& device_p, const ArrayLike& lengths_mm, const char* function) {
    if (device_p.is_none() == lengths_mm.is_none()) {
        throw Error(ErrorCode::Ambiguous, std::string(function) +
                                              ": give either device_p (an (N, 3) array of measured target positions, "
                                              "mm) or lengths_mm (an (N,) array of cable readings, mm), " +
                                              (device_p.is_none() ? "found neither" : "found both"));
    }
    return device_p.is_none() ? Given::Lengths : Given::Positions;
}

std::vector<PointMeasurement> point_measurements(const ArrayLike& joints_deg, const ArrayLike& device_p,
                                                 const ArrayLike& targets) {
    const auto q = joints6(joints_deg, "joints_deg");
    const auto p = points3(device_p, "device_p");
    if (q.size() != p.size()) {
        throw Error(ErrorCode::SizeMismatch, "joints_deg has " + std::to_string(q.size()) + " rows but device_p " +
                                                 std::to_string(p.size()) + "; give one measured position per pose");
    }
    const auto t = target_numbers(targets, q.size(), "targets");
    std::vector<PointMeasurement> out;
    for (std::size_t i = 0; i < q.size(); ++i) out.push_back({q[i], p[i], t[i]});
    return out;
}

std::vector<CableMeasurement> cable_measurements(const ArrayLike& joints_deg, const ArrayLike& lengths_mm,
                                                 const ArrayLike& targets) {
    const auto q = joints6(joints_deg, "joints_deg");
    const auto l = values1(lengths_mm, "lengths_mm", "a cable reading in mm");
    if (q.size() != l.size()) {
        throw Error(ErrorCode::SizeMismatch, "joints_deg has " + std::to_string(q.size()) + " rows but lengths_mm " +
                                                 std::to_string(l.size()) + " entries; give one reading per pose");
    }
    const auto t = target_numbers(targets, q.size(), "targets");
    std::vector<CableMeasurement> out;
    for (std::size_t i = 0; i < q.size(); ++i) out.push_back({q[i], l[i], t[i]});
    return out;
}

/// Applies f(joints) → Eigen::Vector3d to (6,) → (3,) or (N, 6) → (N, 3).
template <typename F>
py::object per_joints3(const ArrayLike& q, F&& f) {
    auto a = as_float_array(q, "joints_deg");
    if (a.ndim() == 1) return np_vec3(f(joints_one(q, "joints_deg")));
    std::vector<Eigen::Vector3d> out;
    for (const auto& j : joints6(q, "joints_deg")) out.push_back(f(j));
    return np_rows3(out);
}

void bind_results(py::module_& m) {
    py::enum_<MeasurementKind>(m, "MeasurementKind", "Which kind of device measured.")
        .value("Position", MeasurementKind::Position)
        .value("CableLength", MeasurementKind::CableLength);
    py::enum_<ParameterKind>(m, "ParameterKind", "What a calibration parameter is.")
        .value("LinkLength", ParameterKind::LinkLength, "a_i, mm")
        .value("LinkTwist", ParameterKind::LinkTwist, "α_i, deg")
        .value("JointDistance", ParameterKind::JointDistance, "d_i, mm")
        .value("JointOffset", ParameterKind::JointOffset, "θ offset, deg")
        .value("ParallelTwist", ParameterKind::ParallelTwist, "Hayati's β_i, deg")
        .value("DeviceTranslation", ParameterKind::DeviceTranslation, "x/y/z of device_T_base, mm")
        .value("DeviceRotation", ParameterKind::DeviceRotation, "w/p/r of device_T_base, deg")
        .value("AnchorPosition", ParameterKind::AnchorPosition, "the cable's fixed point in R, mm")
        .value("LengthOffset", ParameterKind::LengthOffset, "the cable reading's offset, mm")
        .value("TargetPosition", ParameterKind::TargetPosition, "x/y/z of a target on the flange, mm");
    py::enum_<ParameterStatus>(m, "ParameterStatus", "Whether a parameter was estimated.")
        .value("Identified", ParameterStatus::Identified)
        .value("Unidentifiable", ParameterStatus::Unidentifiable, "no pose set separates it: kept at nominal")
        .value("NotExcited", ParameterStatus::NotExcited, "these poses do not separate it: kept at nominal");
    py::enum_<ModelChoice>(m, "ModelChoice", "Which model evaluate() uses.")
        .value("Identified", ModelChoice::Identified)
        .value("Nominal", ModelChoice::Nominal);

    py::class_<CalibrationParameter>(m, "CalibrationParameter",
                                     "One parameter of the error model with its estimate (a record: name, value, "
                                     "std_dev (1σ), status, identified / identifiable flags).")
        .def_readonly("name", &CalibrationParameter::name, "e.g. 'J2 a', 'J3 beta', 'device x', 'target z'")
        .def_readonly("kind", &CalibrationParameter::kind)
        .def_readonly("joint", &CalibrationParameter::joint, "1..6 for kinematic parameters, 0 otherwise")
        .def_readonly("component", &CalibrationParameter::component, "0/1/2 for x/y/z (w/p/r) of frame parameters")
        .def_readonly("target", &CalibrationParameter::target)
        .def_readonly("angle", &CalibrationParameter::angle, "True: degrees, False: mm")
        .def_readonly("nominal", &CalibrationParameter::nominal)
        .def_readonly("value", &CalibrationParameter::value, "identified value (= nominal when not identified)")
        .def_readonly("std_dev", &CalibrationParameter::std_dev, "1σ; 0 when not identified")
        .def_property_readonly(
            "error", [](const CalibrationParameter& p) { return p.value - p.nominal; }, "value − nominal")
        .def_readonly("status", &CalibrationParameter::status)
        .def_property_readonly(
            "identified", [](const CalibrationParameter& p) { return p.status == ParameterStatus::Identified; },
            "True when estimated from the data")
        .def_property_readonly(
            "identifiable", [](const CalibrationParameter& p) { return p.status != ParameterStatus::Unidentifiable; },
            "False when no pose set can separate it from the others")
        .def_readonly("reason", &CalibrationParameter::reason, "why it was not identified (empty when identified)")
        .def("__repr__", &parameter_repr);

    py::class_<ObservabilityIndices>(m, "ObservabilityIndices",
                                     "Observability indices O1–O4 of a pose set (Sun & Hollerbach 2008).")
        .def_readonly("o1", &ObservabilityIndices::o1, "(σ1…σL)^(1/L)/√m (Borm & Menq)")
        .def_readonly("o2", &ObservabilityIndices::o2, "σL/σ1, inverse condition number")
        .def_readonly("o3", &ObservabilityIndices::o3, "σL, smallest singular value")
        .def_readonly("o4", &ObservabilityIndices::o4, "σL²/σ1, noise amplification index")
        .def_property_readonly("singular_values",
                               [](const ObservabilityIndices& o) { return np_values(o.singular_values); })
        .def_readonly("equations", &ObservabilityIndices::equations);
    py::class_<AccuracyStats>(m, "AccuracyStats", "Error statistics of a model over measurements (mm).")
        .def_property_readonly(
            "error_mm", [](const AccuracyStats& s) { return np_values(s.error_mm); }, "|predicted − measured| per pose")
        .def_readonly("mean_mm", &AccuracyStats::mean_mm)
        .def_readonly("rms_mm", &AccuracyStats::rms_mm)
        .def_readonly("max_mm", &AccuracyStats::max_mm);
    py::class_<NominalFit>(m, "NominalFit",
                           "The frames found with the NOMINAL kinematics: the accuracy before calibration.")
        .def_readonly("device_T_base", &NominalFit::device_T_base)
        .def_property_readonly("flange_p_targets", [](const NominalFit& f) { return np_rows3(f.flange_p_targets); })
        .def_property_readonly("base_p_anchor", [](const NominalFit& f) { return np_vec3(f.base_p_anchor); })
        .def_readonly("length_offset_mm", &NominalFit::length_offset_mm)
        .def_readonly("stats", &NominalFit::stats);

    py::class_<Calibration>(m, "Calibration",
                            "The identified robot: model, estimates with uncertainty, residuals and quality. "
                            ".parameters is the list of every parameter of the error model (CalibrationParameter).")
        .def_readonly("kind", &Calibration::kind)
        .def_readonly("robot_name", &Calibration::robot_name)
        .def_readonly("nominal_chain", &Calibration::nominal_chain, "DhChain, dh_chain_of(robot, Modified)")
        .def_readonly("chain", &Calibration::chain, "the identified DhChain")
        .def_readonly("device_T_base", &Calibration::device_T_base,
                      "position devices: the identified device frame (device_T_base @ base_p == device_p)")
        .def_property_readonly(
            "flange_p_targets", [](const Calibration& c) { return np_rows3(c.flange_p_targets); },
            "identified targets on the flange (mm), numpy (T, 3)")
        .def_property_readonly(
            "base_p_anchor", [](const Calibration& c) { return np_vec3(c.base_p_anchor); },
            "cable: the fixed point in R (mm)")
        .def_readonly("length_offset_mm", &Calibration::length_offset_mm, "cable: reading offset (mm)")
        .def_readonly("parameters", &Calibration::parameters, "list of CalibrationParameter")
        .def_readonly("estimated", &Calibration::estimated, "indices into parameters, in the order of the covariance")
        .def_property_readonly(
            "covariance", [](const Calibration& c) { return np_square(c.covariance.size, c.covariance.values); },
            "covariance of the estimated parameters (mm, deg), numpy (L, L)")
        .def_property_readonly(
            "correlation", [](const Calibration& c) { return np_square(c.correlation.size, c.correlation.values); },
            "the covariance normalised to unit diagonal, numpy (L, L)")
        .def_property_readonly(
            "residuals", [](const Calibration& c) { return np_rows3(c.residuals); },
            "predicted − measured per pose (mm), numpy (N, 3); (ΔL, 0, 0) for lengths")
        .def_property_readonly(
            "residual_mm", [](const Calibration& c) { return np_values(c.residual_mm); }, "|residual| per pose")
        .def_readonly("mean_mm", &Calibration::mean_mm)
        .def_readonly("rms_mm", &Calibration::rms_mm)
        .def_readonly("max_mm", &Calibration::max_mm)
        .def_readonly("sigma_mm", &Calibration::sigma_mm, "noise per measured coordinate, sqrt(SSE / (m − L))")
        .def_readonly("nominal", &Calibration::nominal, "NominalFit: the same data with nominal kinematics")
        .def_readonly("observability", &Calibration::observability)
        .def_readonly("iterations", &Calibration::iterations)
        .def_readonly("warnings", &Calibration::warnings, "list of Warning (NotExcited, Outlier, BeyondLimits)")
        .def(
            "predict",
            [](const Calibration& c, const ArrayLike& q, std::size_t target) {
                return per_joints3(q, [&](const std::array<double, 6>& j) { return c.predict(j, target); });
            },
            py::arg("joints_deg"), py::arg("target") = 0,
            "Position of a target in the device frame predicted by the identified model (mm), for (6,) joints → (3,) "
            "or (N, 6) → (N, 3). Raises NonFinite, NotFound (target not calibrated).")
        .def(
            "predict_length",
            [](const Calibration& c, const ArrayLike& q, std::size_t target) -> py::object {
                auto a = as_float_array(q, "joints_deg");
                if (a.ndim() == 1) return py::float_(c.predict_length(joints_one(q, "joints_deg"), target));
                std::vector<double> out;
                for (const auto& j : joints6(q, "joints_deg")) out.push_back(c.predict_length(j, target));
                return np_values(out);
            },
            py::arg("joints_deg"), py::arg("target") = 0,
            "Cable reading predicted by the identified model (mm), (6,) → float or (N, 6) → (N,). Raises WrongKind "
            "for a position-device calibration.")
        .def(
            "base_T_flange",
            [](const Calibration& c, const ArrayLike& q) { return c.base_T_flange(joints_one(q, "joints_deg")); },
            py::arg("joints_deg"), "The flange pose in R by the identified kinematics.")
        .def(
            "base_p_target",
            [](const Calibration& c, const ArrayLike& q, std::size_t target) {
                return per_joints3(q, [&](const std::array<double, 6>& j) { return c.base_p_target(j, target); });
            },
            py::arg("joints_deg"), py::arg("target") = 0,
            "A target's position in R by the identified model (mm), (6,) → (3,) or (N, 6) → (N, 3).")
        .def("base_T_device", &Calibration::base_T_device, "device_T_base.inverse()")
        .def(
            "parameter",
            [](const Calibration& c, const std::string& name) -> py::object {
                const CalibrationParameter* p = c.parameter(name);
                if (p == nullptr) return py::none();
                return py::cast(*p);
            },
            py::arg("name"), "The parameter of this name, or None.");
}

void bind_identification(py::module_& m) {
    py::class_<CalibrationOptions>(m, "CalibrationOptions",
                                   "Options of calibrate(), as keywords: CalibrationOptions(min_poses=30, ...).")
        .def(py::init(
            [](const py::kwargs& kw) { return options_from_kwargs<CalibrationOptions>(kw, "CalibrationOptions"); }))
        .def("__repr__", [](const CalibrationOptions& o) { return options_repr(o, "CalibrationOptions"); })
        .def_readwrite("min_poses", &CalibrationOptions::min_poses, "fewer poses are refused (chapter: at least 30)")
        .def_property(
            "flange_p_target_guess", [](const CalibrationOptions& o) { return np_rows3(o.flange_p_target_guess); },
            [](CalibrationOptions& o, const ArrayLike& v) {
                o.flange_p_target_guess = points3(v, "flange_p_target_guess");
            },
            "initial guesses of the targets on the flange (mm), (T, 3); missing ones start at the flange centre")
        .def_readwrite("max_iterations", &CalibrationOptions::max_iterations)
        .def_readwrite("identifiability_tolerance", &CalibrationOptions::identifiability_tolerance)
        .def_readwrite("fail_on_not_excited", &CalibrationOptions::fail_on_not_excited,
                       "refuse (NotIdentifiable) instead of fixing a not-excited parameter at nominal");

    m.def(
        "calibrate",
        [](const Robot& robot, const ArrayLike& joints_deg, const ArrayLike& device_p, const ArrayLike& lengths_mm,
           const ArrayLike& targets, const CalibrationOptions& options) {
            if (which_measurements(device_p, lengths_mm, "calibrate") == Given::Positions) {
                return calibrate(robot, point_measurements(joints_deg, device_p, targets), options);
            }
            return calibrate(robot, cable_measurements(joints_deg, lengths_mm, targets), options);
        },
        py::arg("robot"), py::arg("joints_deg"), py::kw_only(), py::arg("device_p") = py::none(),
        py::arg("lengths_mm") = py::none(), py::arg("targets") = py::none(), py::arg("options") = CalibrationOptions{},
        "Identifies the robot (chapter §5 steps 1–3) from measured poses: joints_deg (N, 6) as the controller shows "
        "them, and either device_p (N, 3), the target measured by a 3D device (tracker, camera) in its frame, or "
        "lengths_mm (N,), cable readings (DynaCal). targets (N,) numbers the target of each measurement (default "
        "all 0). Levenberg–Marquardt from the nominal model over the identifiable parameters. Returns a "
        "Calibration. Raises cellframe.Error: Ambiguous (both or neither measurement kind), SizeMismatch, "
        "TooFewInputs (< options.min_poses), NonFinite, InvalidArgument, NotIdentifiable, NotConverged.");
    m.def(
        "evaluate",
        [](const Calibration& calibration, const ArrayLike& joints_deg, const ArrayLike& device_p,
           const ArrayLike& lengths_mm, const ArrayLike& targets, ModelChoice model) {
            if (which_measurements(device_p, lengths_mm, "evaluate") == Given::Positions) {
                return evaluate(calibration, point_measurements(joints_deg, device_p, targets), model);
            }
            return evaluate(calibration, cable_measurements(joints_deg, lengths_mm, targets), model);
        },
        py::arg("calibration"), py::arg("joints_deg"), py::kw_only(), py::arg("device_p") = py::none(),
        py::arg("lengths_mm") = py::none(), py::arg("targets") = py::none(), py::arg("model") = ModelChoice::Identified,
        "Errors of the identified (or nominal) model on measurements, e.g. validation poses (mm): AccuracyStats. "
        "Raises WrongKind (other kind of device than the calibration), NotFound, NonFinite, Ambiguous, SizeMismatch.");
}

void bind_planning(py::module_& m) {
    py::enum_<ObservabilityIndex>(m, "ObservabilityIndex", "Which observability index a pose selection maximises.")
        .value("O1", ObservabilityIndex::O1)
        .value("O2", ObservabilityIndex::O2)
        .value("O3", ObservabilityIndex::O3)
        .value("O4", ObservabilityIndex::O4);
    py::class_<PoseSelectionOptions>(m, "PoseSelectionOptions", "Options of the pose planning functions, as keywords.")
        .def(py::init(
            [](const py::kwargs& kw) { return options_from_kwargs<PoseSelectionOptions>(kw, "PoseSelectionOptions"); }))
        .def("__repr__", [](const PoseSelectionOptions& o) { return options_repr(o, "PoseSelectionOptions"); })
        .def_readwrite("kind", &PoseSelectionOptions::kind)
        .def_readwrite("index", &PoseSelectionOptions::index)
        .def_property(
            "flange_p_target", [](const PoseSelectionOptions& o) { return np_vec3(o.flange_p_target); },
            [](PoseSelectionOptions& o, const ArrayLike& v) { o.flange_p_target = vector3(v, "flange_p_target"); },
            "where the target will be on the flange (mm)")
        .def_property(
            "base_p_anchor",
            [](const PoseSelectionOptions& o) -> py::object {
                if (!o.base_p_anchor) return py::none();
                return np_vec3(*o.base_p_anchor);
            },
            [](PoseSelectionOptions& o, const ArrayLike& v) {
                if (v.is_none()) {
                    o.base_p_anchor.reset();
                } else {
                    o.base_p_anchor = vector3(v, "base_p_anchor");
                }
            },
            "cable devices: where the fixed point will be in R (mm); required for CableLength")
        .def_readwrite("identifiability_tolerance", &PoseSelectionOptions::identifiability_tolerance);
    m.def(
        "observability",
        [](const Robot& robot, const ArrayLike& poses, const PoseSelectionOptions& options) {
            return observability(robot, joints6(poses, "poses"), options);
        },
        py::arg("robot"), py::arg("poses"), py::arg("options") = PoseSelectionOptions{},
        "Observability indices of a pose set (N, 6 joints in deg) for the structurally identifiable parameters. "
        "Raises InvalidArgument (cable plan without base_p_anchor), NonFinite, TooFewInputs.");
    py::class_<PosePlan>(m, "PosePlan", "A chosen set of calibration poses.")
        .def_readonly("selected", &PosePlan::selected, "indices into the candidates, in the order chosen")
        .def_readonly("indices", &PosePlan::indices, "ObservabilityIndices of the selected set")
        .def_property_readonly("index_history", [](const PosePlan& p) { return np_values(p.index_history); })
        .def_readonly("unidentifiable", &PosePlan::unidentifiable)
        .def_readonly("not_excited", &PosePlan::not_excited)
        .def_readonly("warnings", &PosePlan::warnings);
    m.def(
        "plan_calibration_poses",
        [](const Robot& robot, const ArrayLike& candidates, std::size_t count, const PoseSelectionOptions& options) {
            return plan_calibration_poses(robot, joints6(candidates, "candidates"), count, options);
        },
        py::arg("robot"), py::arg("candidates"), py::arg("count"), py::arg("options") = PoseSelectionOptions{},
        "Chooses count calibration poses from candidate joint sets (N, 6 deg) that excite every identifiable "
        "parameter (greedy log det, then the chosen index). Raises InvalidArgument, TooFewInputs, NotIdentifiable, "
        "NonFinite.");
}

void bind_compensation(py::module_& m) {
    py::class_<CompensationOptions>(m, "CompensationOptions", "Options of the compensation, as keywords.")
        .def(py::init(
            [](const py::kwargs& kw) { return options_from_kwargs<CompensationOptions>(kw, "CompensationOptions"); }))
        .def("__repr__", [](const CompensationOptions& o) { return options_repr(o, "CompensationOptions"); })
        .def_readwrite("tolerance_mm", &CompensationOptions::tolerance_mm)
        .def_readwrite("tolerance_rad", &CompensationOptions::tolerance_rad)
        .def_readwrite("max_iterations", &CompensationOptions::max_iterations);
    py::class_<CompensatedPoint>(m, "CompensatedPoint", "A compensated point.")
        .def_property_readonly(
            "joints_deg", [](const CompensatedPoint& c) { return np_joints(c.joints_deg); },
            "q*: the joints that put the identified robot's flange on the target")
        .def_readonly("base_T_flange_filtered", &CompensatedPoint::base_T_flange_filtered,
                      "FK_nominal(q*): the Cartesian target to send to the controller")
        .def_readonly("config", &CompensatedPoint::config, "CONFIG of q*")
        .def_readonly("within_limits", &CompensatedPoint::within_limits)
        .def_readonly("residual_mm", &CompensatedPoint::residual_mm)
        .def_readonly("residual_deg", &CompensatedPoint::residual_deg)
        .def_readonly("correction_mm", &CompensatedPoint::correction_mm, "|filtered − target| translation")
        .def_readonly("correction_deg", &CompensatedPoint::correction_deg)
        .def_readonly("iterations", &CompensatedPoint::iterations);
    m.def("compensate", &compensate, py::arg("calibration"), py::arg("robot"), py::arg("base_T_flange"),
          py::arg("config"), py::arg("options") = CompensationOptions{},
          "Compensates one flange target (in R, mm) for the identified robot: Newton on the identified model seeded "
          "by the nominal IK in config. Raises Unreachable, JointLimit, NotConverged.");
    m.def(
        "compensate_nearest",
        [](const Calibration& cal, const Robot& robot, const Pose& target, const ArrayLike& seed,
           const CompensationOptions& options) {
            return compensate_nearest(cal, robot, target, joints_one(seed, "seed_deg"), options);
        },
        py::arg("calibration"), py::arg("robot"), py::arg("base_T_flange"), py::arg("seed_deg"),
        py::arg("options") = CompensationOptions{},
        "As compensate, seeded by the nominal solution nearest to seed_deg (6 joints, deg).");
    m.def(
        "compensate_points",
        [](const Calibration& cal, const Robot& robot, const std::vector<CartesianPoint>& points,
           const FrameTable& frames,
           const CompensationOptions& options) { return compensate_points(cal, robot, points, frames, options); },
        py::arg("calibration"), py::arg("robot"), py::arg("points"), py::arg("frames"),
        py::arg("options") = CompensationOptions{},
        "Compensates Cartesian program points (each flange target flange_in_base(point, frames), in its CONFIG): a "
        "list of CompensatedPoint. Raises as compensate (naming the point), OutOfRange.");
    m.def(
        "compensate_program",
        [](const Calibration& cal, const Robot& robot, const std::vector<CartesianPoint>& points,
           const FrameTable& frames,
           const CompensationOptions& options) { return compensate_program(cal, robot, points, frames, options); },
        py::arg("calibration"), py::arg("robot"), py::arg("points"), py::arg("frames"),
        py::arg("options") = CompensationOptions{},
        "The compensated program as Cartesian points for the controller (each re-expressed in its own UF/UT with "
        "the CONFIG of q*). Raises as compensate_points.");
    m.def(
        "compensate_program_joints",
        [](const Calibration& cal, const Robot& robot, const std::vector<CartesianPoint>& points,
           const FrameTable& frames, const CompensationOptions& options) {
            return compensate_program_joints(cal, robot, points, frames, options);
        },
        py::arg("calibration"), py::arg("robot"), py::arg("points"), py::arg("frames"),
        py::arg("options") = CompensationOptions{},
        "The compensated program as joint points q*. Raises as compensate_points.");
}

void bind_calibrated_frames(py::module_& m) {
    m.def(
        "tool_from_target",
        [](const Calibration& cal, const ArrayLike& R, std::size_t target) {
            return tool_from_target(cal, matrix3(R, "flange_R_tool"), target);
        },
        py::arg("calibration"), py::arg("flange_R_tool"), py::arg("target") = 0,
        "UT from a calibration whose target was the tool tip: the identified tip with the given orientation "
        "(3, 3). Raises NotFound, NotRigid.");
    m.def(
        "tool_from_targets",
        [](const Calibration& cal, const ArrayLike& tool_p) {
            return tool_from_targets(cal, points3(tool_p, "tool_p_targets"));
        },
        py::arg("calibration"), py::arg("tool_p_targets"),
        "UT from three or more targets with known positions in the tool frame (T, 3 mm): FrameFit with pose = "
        "flange_T_tool. Raises SizeMismatch, and as fit_frame.");
    py::class_<AnchorFit>(m, "AnchorFit", "The cable's fixed point found with the calibrated robot.")
        .def_property_readonly("base_p_anchor", [](const AnchorFit& a) { return np_vec3(a.base_p_anchor); })
        .def_readonly("length_offset_mm", &AnchorFit::length_offset_mm)
        .def_property_readonly("std_dev_mm", [](const AnchorFit& a) { return np_vec3(a.std_dev_mm); })
        .def_readonly("length_offset_std_mm", &AnchorFit::length_offset_std_mm)
        .def_property_readonly("residual_mm", [](const AnchorFit& a) { return np_values(a.residual_mm); })
        .def_readonly("rms_mm", &AnchorFit::rms_mm)
        .def_readonly("max_mm", &AnchorFit::max_mm);
    m.def(
        "locate_anchor",
        [](const Calibration& cal, const ArrayLike& joints_deg, const ArrayLike& lengths_mm, const ArrayLike& targets,
           std::optional<double> length_offset_mm) {
            return locate_anchor(cal, cable_measurements(joints_deg, lengths_mm, targets), length_offset_mm);
        },
        py::arg("calibration"), py::arg("joints_deg"), py::arg("lengths_mm"), py::arg("targets") = py::none(),
        py::arg("length_offset_mm") = py::none(),
        "Locates the cable device's fixed point in R from cable readings with the calibrated robot (length offset "
        "fitted unless given). Raises TooFewInputs, NotIdentifiable, NonFinite, NotFound, SizeMismatch.");
    m.def(
        "locate_fixture",
        [](const ArrayLike& fixture_p, const ArrayLike& base_p) {
            return locate_fixture(points3(fixture_p, "fixture_p_alignment"), points3(base_p, "base_p_alignment"));
        },
        py::arg("fixture_p_alignment"), py::arg("base_p_alignment"),
        "A fixture frame from its alignment points (on the drawing, measured in R; (N, 3) mm): FrameFit with pose = "
        "base_T_fixture. Raises as fit_frame.");
}

void bind_robot_transfer(py::module_& m) {
    py::class_<CalibratedRobot>(m, "CalibratedRobot", "A robot with its identification.")
        .def(py::init([](const Robot& r, const Calibration& c) {
                 return CalibratedRobot{r, c};
             }),
             py::arg("robot"), py::arg("calibration"))
        .def_readonly("robot", &CalibratedRobot::robot)
        .def_readonly("calibration", &CalibratedRobot::calibration);
    m.def("realized_point", &realized_point, py::arg("robot"), py::arg("point"), py::arg("frames"),
          "What a Cartesian point really does on a calibrated robot: nominal IK, then the identified model's flange "
          "pose, in the point's UF/UT.");
    py::class_<RobotTransferOptions>(m, "RobotTransferOptions", "Options of transfer_to_robot, as keywords.")
        .def(py::init(
            [](const py::kwargs& kw) { return options_from_kwargs<RobotTransferOptions>(kw, "RobotTransferOptions"); }))
        .def("__repr__", [](const RobotTransferOptions& o) { return options_repr(o, "RobotTransferOptions"); })
        .def_readwrite("mode", &RobotTransferOptions::mode)
        .def_readwrite("tools", &RobotTransferOptions::tools)
        .def_readwrite("robot_b_tools", &RobotTransferOptions::robot_b_tools)
        .def_readwrite("compensation", &RobotTransferOptions::compensation);
    py::class_<RobotTransfer>(m, "RobotTransfer", "A program converted for robot B.")
        .def_readonly("points", &RobotTransfer::points)
        .def_readonly("joints", &RobotTransfer::joints)
        .def_readonly("frames", &RobotTransfer::frames)
        .def_readonly("compensation", &RobotTransfer::compensation)
        .def_property_readonly("shift_mm", [](const RobotTransfer& t) { return np_values(t.shift_mm); });
    m.def(
        "transfer_to_robot",
        [](const CalibratedRobot& a, const CalibratedRobot& b, const std::vector<CartesianPoint>& points_a,
           const FrameTable& frames_a, const Pose& baseB_T_baseA, const RobotTransferOptions& options) {
            return transfer_to_robot(a, b, points_a, frames_a, baseB_T_baseA, options);
        },
        py::arg("a"), py::arg("b"), py::arg("points_a"), py::arg("frames_a"), py::arg("baseB_T_baseA"),
        py::arg("options") = RobotTransferOptions{},
        "Converts Cartesian points of calibrated robot A for calibrated robot B (realized on A, cell transfer, "
        "compensated on B).");
    m.def(
        "transfer_joints_to_robot",
        [](const CalibratedRobot& a, const CalibratedRobot& b, const ArrayLike& joints_a, const Pose& baseB_T_baseA,
           const Pose& tool_a, const Pose& tool_b, const CompensationOptions& options) {
            return transfer_joints_to_robot(a, b, joints6(joints_a, "joints_a"), baseB_T_baseA, tool_a, tool_b,
                                            options);
        },
        py::arg("a"), py::arg("b"), py::arg("joints_a"), py::arg("baseB_T_baseA"), py::arg("flange_T_tool_a"),
        py::arg("flange_T_tool_b"), py::arg("options") = CompensationOptions{},
        "Converts joint points (N, 6 deg) of robot A for robot B: a list of CompensatedPoint.");
}

}  // namespace

void bind_apps_calibration(py::module_& m) {
    bind_dh_chain(m);
    bind_results(m);
    bind_identification(m);
    bind_planning(m);
    bind_compensation(m);
    bind_calibrated_frames(m);
    bind_robot_transfer(m);
}

}  // namespace cellframe::python
