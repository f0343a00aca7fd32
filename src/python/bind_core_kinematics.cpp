// Robots (kinematics/robot.hpp, robots.hpp), fk / ik with every solution and their vectorised forms,
// DH chains (dh_chain.hpp), joint ↔ Cartesian (representation.hpp) and motion checks (motion.hpp).

#include <cellframe/core/format.hpp>
#include <cellframe/kinematics/dh_chain.hpp>
#include <cellframe/kinematics/motion.hpp>
#include <cellframe/kinematics/representation.hpp>
#include <cellframe/kinematics/robot.hpp>
#include <cellframe/kinematics/robot_file.hpp>
#include <cellframe/kinematics/robots.hpp>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bind_core_parts.hpp"
#include "bindings.hpp"
#include "convert.hpp"

namespace cellframe::python {

namespace {

/// A finite number for an argument of a function that would return NaN for it (a time, an angle,
/// a tolerance): NonFinite naming the argument, OutOfRange beyond `limit`.
double finite_arg(double v, const char* what, double limit = 1e6) {
    if (!std::isfinite(v)) {
        throw Error(ErrorCode::NonFinite,
                    std::string(what) + " is " + (std::isnan(v) ? "NaN" : "infinite") + ": it must be a finite number");
    }
    if (std::abs(v) > limit) {
        throw Error(ErrorCode::OutOfRange, std::string(what) + " is " + format_number(v, 3) + ": it must lie within ±" +
                                               format_number(limit, 0));
    }
    return v;
}

/// An N×4×4 array (or one 4×4) of rigid matrices as poses, each checked (the error names the row).
std::vector<Pose> poses_of(const py::handle& obj, const char* what, bool& single) {
    if (py::isinstance<Pose>(obj)) {
        single = true;
        return {obj.cast<Pose>()};
    }
    if (py::isinstance<py::list>(obj) || py::isinstance<py::tuple>(obj)) {
        const py::sequence seq = py::reinterpret_borrow<py::sequence>(obj);
        if (seq.size() > 0 && py::isinstance<Pose>(seq[0])) {
            std::vector<Pose> out;
            out.reserve(seq.size());
            for (std::size_t i = 0; i < seq.size(); ++i) {
                if (!py::isinstance<Pose>(seq[i])) {
                    throw Error(ErrorCode::InvalidArgument,
                                std::string(what) + ": item " + std::to_string(i) + " is not a Pose");
                }
                out.push_back(seq[i].cast<Pose>());
            }
            single = false;
            return out;
        }
    }
    const Stack s = stack_of(obj, {4, 4}, what, "rigid homogeneous matrices, or a list of Pose");
    single = s.single;
    std::vector<Pose> out;
    out.reserve(static_cast<std::size_t>(s.count));
    for (py::ssize_t i = 0; i < s.count; ++i) {
        require_finite_item(s, i, 16, what);
        const double* d = s.item(i, 16);
        Eigen::Matrix4d M;
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) M(r, c) = d[4 * r + c];
        try {
            out.push_back(Pose::from_matrix(M));
        } catch (const Error& e) {
            if (s.single) throw;
            throw Error(e.code(), std::string(what) + ", row " + std::to_string(i) + ": " + e.what());
        }
    }
    return out;
}

/// Runs f(i) for each row and prefixes a library error with the row (when there are several).
template <typename F>
void for_rows(py::ssize_t n, bool single, const char* what, F&& f) {
    for (py::ssize_t i = 0; i < n; ++i) {
        try {
            f(i);
        } catch (const Error& e) {
            if (single) throw;
            throw Error(e.code(), std::string(what) + ", row " + std::to_string(i) + ": " + e.what());
        }
    }
}

void write_matrix(double* out, const Pose& T) {
    const Eigen::Matrix4d M = T.matrix();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out[4 * r + c] = M(r, c);
}

/// Forward kinematics of one (6,) or N (N, 6) joint sets.
py::object forward_any(const Robot& robot, const py::handle& joints, const std::optional<Pose>& tool) {
    const Stack s = stack_of(joints, {6}, "joints", "J1..J6 in degrees");
    if (s.single) {
        const Joints q = joints_of(joints, "joints");
        return py::cast(tool ? robot.forward(q, *tool) : robot.forward(q));
    }
    py::array_t<double> out = new_array({s.count, 4, 4});
    double* o = out.mutable_data();
    {
        py::gil_scoped_release release;  // the loop touches no Python object
        for_rows(s.count, false, "joints", [&](py::ssize_t i) {
            require_finite_item(s, i, 6, "joints");
            Joints q;
            std::memcpy(q.data(), s.item(i, 6), sizeof(double) * 6);
            write_matrix(o + 16 * i, tool ? robot.forward(q, *tool) : robot.forward(q));
        });
    }
    return out;
}

/// Every IK solution of N poses as arrays (no NaN: unused slots are zero and flagged by `count`).
struct IkBatch {
    py::array_t<double> joints;       // (N, 8, 6)
    py::array_t<std::int64_t> count;  // (N,)
    py::array_t<bool> within_limits;  // (N, 8)
    std::vector<std::vector<Config>> configs;
};

IkBatch inverse_batch(const Robot& robot, const py::handle& poses) {
    bool single = false;
    const std::vector<Pose> T = poses_of(poses, "poses", single);
    const auto n = static_cast<py::ssize_t>(T.size());
    IkBatch b;
    b.joints = new_array({n, 8, 6});
    b.count = py::array_t<std::int64_t>(n);
    b.within_limits = py::array_t<bool>({n, py::ssize_t{8}});
    double* j = b.joints.mutable_data();
    std::int64_t* c = b.count.mutable_data();
    bool* w = b.within_limits.mutable_data();
    std::memset(j, 0, sizeof(double) * static_cast<std::size_t>(n * 48));
    std::memset(w, 0, sizeof(bool) * static_cast<std::size_t>(n * 8));
    b.configs.resize(T.size());
    {
        py::gil_scoped_release release;  // touches no Python object (configs is a C++ vector)
        // Robot::inverse_batch: solution k of pose i is exactly inverse(pose i)[k] (issue 17)
        IkBatchResult res;
        robot.inverse_batch(T, res);
        for (py::ssize_t i = 0; i < n; ++i) {
            const auto ui = static_cast<std::size_t>(i);
            c[i] = static_cast<std::int64_t>(res.count[ui]);
            for (std::size_t k = 0; k < res.count[ui]; ++k) {
                const std::size_t slot = IkBatchResult::slots * ui + k;
                std::memcpy(j + 48 * i + 6 * static_cast<py::ssize_t>(k), res.joints_deg.data() + 6 * slot,
                            sizeof(double) * 6);
                w[8 * i + static_cast<py::ssize_t>(k)] = res.within_limits[slot] != 0;
                b.configs[ui].push_back(res.config[slot]);
            }
        }
    }
    return b;
}

py::array_t<double> joints_rows(const std::vector<Joints>& rows) {
    py::array_t<double> out = new_array({static_cast<py::ssize_t>(rows.size()), 6});
    double* o = out.mutable_data();
    for (std::size_t i = 0; i < rows.size(); ++i) std::memcpy(o + 6 * i, rows[i].data(), sizeof(double) * 6);
    return out;
}

std::vector<IkSolution> to_list(const IkSolutions& s) { return {s.begin(), s.end()}; }

std::string joints_text(const Joints& q) {
    std::string s = "[";
    for (std::size_t i = 0; i < 6; ++i) s += (i ? ", " : "") + format_number(q[i], 3);
    return s + "]";
}

}  // namespace

void bind_core_kinematics(py::module_& m) {
    // ---- the model ----------------------------------------------------------------------------
    py::class_<OpwGeometry>(m, "OpwGeometry",
                            "OPW geometric parameters (Brandstötter, Angerer, Hofbaur 2014), mm: a1, a2, b, c1..c4.")
        .def(py::init<>())
        .def_readwrite("a1", &OpwGeometry::a1, "J1 axis → J2 axis, horizontal, mm")
        .def_readwrite("a2", &OpwGeometry::a2, "forearm offset, mm (FANUC: negative = up)")
        .def_readwrite("b", &OpwGeometry::b, "lateral offset along the J2 axis, mm")
        .def_readwrite("c1", &OpwGeometry::c1, "foot → J2 axis height, mm")
        .def_readwrite("c2", &OpwGeometry::c2, "J2 → J3 (upper arm), mm")
        .def_readwrite("c3", &OpwGeometry::c3, "J3 → wrist centre along J4, mm")
        .def_readwrite("c4", &OpwGeometry::c4, "wrist centre → flange along J6, mm");
    py::class_<JointMapping>(m, "JointMapping",
                             "Controller joints → OPW model angles: θ_i = sign_i·u_i + offset_deg_i, u3 = J3 + J2 when "
                             "j2_j3_coupled (FANUC).")
        .def(py::init<>())
        .def_readwrite("offset_deg", &JointMapping::offset_deg)
        .def_readwrite("sign", &JointMapping::sign)
        .def_readwrite("j2_j3_coupled", &JointMapping::j2_j3_coupled);
    py::class_<JointLimits>(m, "JointLimits", "Joint limits, degrees, as the controller shows them.")
        .def(py::init<>())
        .def_readwrite("min_deg", &JointLimits::min_deg)
        .def_readwrite("max_deg", &JointLimits::max_deg);
    py::class_<ConfigConvention>(m, "ConfigConvention",
                                 "Which joints the CONFIG turn numbers belong to (0-based) and the sense of the flip "
                                 "letter.")
        .def(py::init<>())
        .def_readwrite("turn_joints", &ConfigConvention::turn_joints)
        .def_readwrite("flip_when_j5_positive", &ConfigConvention::flip_when_j5_positive);
    py::class_<RobotModel>(m, "RobotModel",
                           "Everything that defines a robot arm; checked when a Robot is made from it.")
        .def(py::init<>())
        .def_readwrite("name", &RobotModel::name)
        .def_readwrite("geometry", &RobotModel::geometry)
        .def_readwrite("mapping", &RobotModel::mapping)
        .def_readwrite("limits", &RobotModel::limits)
        .def_readwrite("max_speed_deg_s", &RobotModel::max_speed_deg_s)
        .def_readwrite("max_accel_deg_s2", &RobotModel::max_accel_deg_s2)
        .def_readwrite("base_T_foot", &RobotModel::base_T_foot,
                       "The OPW model frame `foot` in the robot's base frame (FANUC: Tz(-c1)).")
        .def_readwrite("config_convention", &RobotModel::config_convention);

    py::class_<IkSolution>(m, "IkSolution",
                           "One inverse-kinematics solution: joints as the controller shows them, its CONFIG, and "
                           "whether every joint is within the limits.")
        .def_property_readonly(
            "joints_deg", [](const IkSolution& s) { return to_numpy(s.joints_deg); }, "J1..J6, degrees (numpy (6,)).")
        .def_readonly("config", &IkSolution::config)
        .def_readonly("within_limits", &IkSolution::within_limits)
        .def("__repr__", [](const IkSolution& s) {
            return "IkSolution(" + joints_text(s.joints_deg) + ", '" + s.config.to_string() +
                   "', within_limits=" + (s.within_limits ? "True" : "False") + ")";
        });
    py::class_<SingularityDistances>(m, "SingularityDistances", "Distances of a joint set to the three singularities.")
        .def_readonly("wrist_deg", &SingularityDistances::wrist_deg, "|J5| to the nearest of 0/180 deg")
        .def_readonly("shoulder_mm", &SingularityDistances::shoulder_mm, "wrist centre to the J1 axis, mm")
        .def_readonly("elbow_deg", &SingularityDistances::elbow_deg, "elbow to stretched or folded, deg")
        .def("__repr__", [](const SingularityDistances& d) {
            return "SingularityDistances(wrist_deg=" + format_number(d.wrist_deg, 6) +
                   ", shoulder_mm=" + format_number(d.shoulder_mm, 6) + ", elbow_deg=" + format_number(d.elbow_deg, 6) +
                   ")";
        });
    py::class_<SingularityThresholds>(m, "SingularityThresholds", "Thresholds for 'too near a singularity'.")
        .def(py::init([](double w, double s, double e) {
                 return SingularityThresholds{w, s, e};
             }),
             py::arg("wrist_deg") = tol::wrist_singularity_deg, py::arg("shoulder_mm") = tol::shoulder_singularity_mm,
             py::arg("elbow_deg") = tol::elbow_singularity_deg)
        .def_readwrite("wrist_deg", &SingularityThresholds::wrist_deg)
        .def_readwrite("shoulder_mm", &SingularityThresholds::shoulder_mm)
        .def_readwrite("elbow_deg", &SingularityThresholds::elbow_deg);

    py::class_<IkBatch>(
        m, "IkBatch",
        "Every inverse-kinematics solution of N poses as arrays: joints (N, 8, 6) deg, count (N,) "
        "solutions per pose, within_limits (N, 8); rows beyond count[i] are zero (never NaN). configs[i] "
        "lists the CONFIG of each solution of pose i.")
        .def_readonly("joints", &IkBatch::joints)
        .def_readonly("count", &IkBatch::count)
        .def_readonly("within_limits", &IkBatch::within_limits)
        .def_readonly("configs", &IkBatch::configs)
        .def("__len__", [](const IkBatch& b) { return b.configs.size(); });

    // ---- Robot --------------------------------------------------------------------------------
    py::class_<Robot>(
        m, "Robot",
        "A 6-axis arm with a spherical wrist in the OPW parameterisation, in the controller's conventions "
        "(joint values as shown, degrees; poses base_T_flange in the robot's base frame, mm). Immutable.")
        .def(py::init<RobotModel>(), py::arg("model"),
             "Makes a robot from its model. Raises NonFinite, OutOfRange, InvalidArgument for a degenerate model.")
        .def_static(
            "preset", [](const std::string& name) { return robot_preset(name); }, py::arg("name"),
            "A preset by its short name, as the CLI's --robot: 'lrmate200id' (FANUC LR Mate 200iD), 'm10ia' "
            "(M-10iA), 'r2000ic165f' (R-2000iC/165F); the library's long names (fanuc_lrmate_200id) work too. "
            "Raises NotFound for another name, listing the presets.")
        .def_static(
            "preset_names",
            []() {
                std::vector<std::string> v;
                for (const auto& p : robot_presets()) v.emplace_back(p.name);
                return v;
            },
            "The short names Robot.preset accepts.")
        .def_static(
            "from_json",
            [](const std::string& text, const std::string& source) { return robot_from_json(text, source); },
            py::arg("text"), py::arg("source") = "model",
            "A robot from the text of a model file (docs/kinematics.md, robot model files). Every bad field raises "
            "cellframe.Error naming source:line:column, the field, the value found and what is expected.")
        .def_static(
            "from_file", [](const std::filesystem::path& path) { return read_robot_file(path); }, py::arg("path"),
            "A robot from a model file (FILE.json, as `cellframe robot show NAME --json` writes it). IoError, "
            "ParseError or ResourceLimit (over 1 MiB) name the file.")
        .def(
            "to_json", [](const Robot& r) { return robot_to_json(r.model()); },
            "The model file text of this robot: Robot.from_json(r.to_json()) gives the same robot (exactly, but "
            "base_T_foot, stored as X,Y,Z,W,P,R: within ~1e-13).")
        .def(py::pickle([](const Robot& r) { return robot_to_json(r.model()); },
                        [](const std::string& text) { return robot_from_json(text, "<pickled Robot>"); }))
        .def_property_readonly("model", &Robot::model)
        .def_property_readonly("name", &Robot::name)
        .def(
            "forward",
            [](const Robot& r, const py::handle& q, const std::optional<Pose>& tool) {
                return forward_any(r, q, tool);
            },
            py::arg("joints"), py::arg("flange_T_tool") = py::none(),
            "Forward kinematics (Eq. 4): base_T_flange (or base_T_tool with flange_T_tool) of joints (6,) deg as a "
            "Pose; of N joint sets (N, 6) as an (N, 4, 4) array (the loop in C++; an error names the row). Limits "
            "are not checked (check_limits).")
        .def(
            "wrist_center",
            [](const Robot& r, const py::handle& q) { return to_numpy(r.wrist_center(joints_of(q, "joints"))); },
            py::arg("joints"), "The wrist centre in the base frame, mm (numpy (3,)).")
        .def(
            "inverse",
            [](const Robot& r, const Pose& T, const py::object& seed) {
                if (seed.is_none()) return to_list(r.inverse(T));
                return to_list(r.inverse(T, joints_of(seed, "seed")));
            },
            py::arg("base_T_flange"), py::arg("seed") = py::none(),
            "Closed-form inverse kinematics: every solution (up to 8) with its CONFIG and within_limits, as a list "
            "(empty when out of reach, never NaN). With a seed, J4 at a wrist singularity is the seed's J4.")
        .def(
            "inverse_batch", [](const Robot& r, const py::handle& poses) { return inverse_batch(r, poses); },
            py::arg("poses"),
            "Every solution for N poses ((N, 4, 4) array or a list of Pose) as an IkBatch of arrays (loop in C++).")
        .def(
            "config_of", [](const Robot& r, const py::handle& q) { return r.config_of(joints_of(q, "joints")); },
            py::arg("joints"), "FANUC CONFIG of a joint set (docs/kinematics.md, 'CONFIG').")
        .def(
            "solve",
            [](const Robot& r, const py::handle& poses, const Config& c) -> py::object {
                bool single = false;
                const std::vector<Pose> T = poses_of(poses, "poses", single);
                if (single) return to_numpy(r.solve(T[0], c));
                std::vector<Joints> rows(T.size());
                for_rows(static_cast<py::ssize_t>(T.size()), false, "poses", [&](py::ssize_t i) {
                    rows[static_cast<std::size_t>(i)] = r.solve(T[static_cast<std::size_t>(i)], c);
                });
                return joints_rows(rows);
            },
            py::arg("base_T_flange"), py::arg("config"),
            "The joints (6,) for base_T_flange in the given CONFIG, as the controller chooses them; for N poses an "
            "(N, 6) array. Raises Unreachable (listing the configurations that reach it) or JointLimit.")
        .def(
            "solve_nearest",
            [](const Robot& r, const py::handle& poses, const py::handle& seed, bool follow) -> py::object {
                bool single = false;
                const std::vector<Pose> T = poses_of(poses, "poses", single);
                Joints s = joints_of(seed, "seed");
                if (single) return py::cast(r.solve_nearest(T[0], s));
                std::vector<Joints> rows(T.size());
                for_rows(static_cast<py::ssize_t>(T.size()), false, "poses", [&](py::ssize_t i) {
                    rows[static_cast<std::size_t>(i)] = r.solve_nearest(T[static_cast<std::size_t>(i)], s).joints_deg;
                    if (follow) s = rows[static_cast<std::size_t>(i)];
                });
                return joints_rows(rows);
            },
            py::arg("base_T_flange"), py::arg("seed"), py::arg("follow") = true,
            "The solution within the limits nearest the seed (shortest joint move), an IkSolution. For N poses an "
            "(N, 6) array; with follow=True each pose is seeded with the previous solution (a path).")
        .def(
            "within_limits",
            [](const Robot& r, const py::handle& q) { return r.within_limits(joints_of(q, "joints")); },
            py::arg("joints"), "True when every joint lies within its limits.")
        .def(
            "check_limits", [](const Robot& r, const py::handle& q) { r.check_limits(joints_of(q, "joints")); },
            py::arg("joints"), "Raises JointLimit naming the first joint beyond its limit, its value and the limit.")
        .def(
            "singularity_distances",
            [](const Robot& r, const py::handle& q) { return r.singularity_distances(joints_of(q, "joints")); },
            py::arg("joints"), "Distances of the joints to the wrist, shoulder and elbow singularities.")
        .def(
            "check_singularity",
            [](const Robot& r, const py::handle& q, const SingularityThresholds& t) {
                r.check_singularity(joints_of(q, "joints"), t);
            },
            py::arg("joints"), py::arg("thresholds") = SingularityThresholds{},
            "Raises Singular when nearer than the thresholds to a singularity (which one, the distance, the "
            "threshold).")
        .def(
            "model_angles_rad",
            [](const Robot& r, const py::handle& q) { return to_numpy(r.model_angles_rad(joints_of(q, "joints"))); },
            py::arg("joints"), "The OPW model angles θ (radians) of controller joints, for other solvers.")
        .def(
            "joints_from_model_rad",
            [](const Robot& r, const py::handle& th) {
                const auto theta = vector_n<6>(th, "theta", "model angles in radians");
                for (double v : theta) (void)finite_arg(v, "theta (rad)", 1e4);
                return to_numpy(r.joints_from_model_rad(theta));
            },
            py::arg("theta"), "Controller joints (deg) of OPW model angles θ (rad).")
        .def("__repr__", [](const Robot& r) { return "Robot('" + r.name() + "')"; });

    py::module_ robots_m = m.def_submodule("robots", "Presets of real arms (kinematics/robots.hpp).");
    robots_m.def("fanuc_lrmate_200id", &robots::fanuc_lrmate_200id, "FANUC LR Mate 200iD (717 mm reach).");
    robots_m.def("fanuc_m10ia", &robots::fanuc_m10ia, "FANUC M-10iA (1420 mm reach).");
    robots_m.def("fanuc_r2000ic_165f", &robots::fanuc_r2000ic_165f, "FANUC R-2000iC/165F (2655 mm reach).");

    m.def(
        "load_robot", [](const std::string& name_or_path) { return load_robot(name_or_path); }, py::arg("name_or_path"),
        "A preset by name (Robot.preset) or a model file by path (Robot.from_file), as the CLI's --robot.");
    m.def(
        "fk",
        [](const Robot& r, const py::handle& q, const std::optional<Pose>& tool) { return forward_any(r, q, tool); },
        py::arg("robot"), py::arg("joints"), py::arg("flange_T_tool") = py::none(),
        "Robot.forward as a function: joints (6,) → Pose, (N, 6) → (N, 4, 4) array (`cellframe fk`).");
    m.def(
        "ik",
        [](const Robot& r, const py::handle& poses, const std::optional<Config>& config) -> py::object {
            bool single = false;
            const std::vector<Pose> T = poses_of(poses, "poses", single);
            if (config) {
                if (single) return to_numpy(r.solve(T[0], *config));
                std::vector<Joints> rows(T.size());
                for_rows(static_cast<py::ssize_t>(T.size()), false, "poses", [&](py::ssize_t i) {
                    rows[static_cast<std::size_t>(i)] = r.solve(T[static_cast<std::size_t>(i)], *config);
                });
                return joints_rows(rows);
            }
            if (single) return py::cast(to_list(r.inverse(T[0])));
            return py::cast(inverse_batch(r, poses));
        },
        py::arg("robot"), py::arg("base_T_flange"), py::arg("config") = py::none(),
        "Inverse kinematics (`cellframe ik`): for one pose every solution (a list of IkSolution), or with config the "
        "joints (6,) of that CONFIG (Robot.solve); for N poses an IkBatch, or with config an (N, 6) array.");

    // ---- DH chains ----------------------------------------------------------------------------
    py::enum_<DhConvention>(m, "DhConvention", "Standard (DH 1955, Paul) or Modified (Craig 1986).")
        .value("Standard", DhConvention::Standard)
        .value("Modified", DhConvention::Modified);
    py::class_<DhJoint>(m, "DhJoint", "The DH parameters of one revolute joint (mm, deg).")
        .def(py::init<>())
        .def_readwrite("a_mm", &DhJoint::a_mm)
        .def_readwrite("alpha_deg", &DhJoint::alpha_deg)
        .def_readwrite("d_mm", &DhJoint::d_mm)
        .def_readwrite("theta_offset_deg", &DhJoint::theta_offset_deg)
        .def_readwrite("beta_deg", &DhJoint::beta_deg)
        .def_readwrite("direction", &DhJoint::direction);
    py::class_<DhChain>(m, "DhChain",
                        "A serial chain of revolute joints: base_T_flange = base_T_chain · Π T_i(θ_i) · last_T_flange.")
        .def(py::init<>())
        .def_readwrite("convention", &DhChain::convention)
        .def_readwrite("joints", &DhChain::joints)
        .def_readwrite("base_T_chain", &DhChain::base_T_chain)
        .def_readwrite("last_T_flange", &DhChain::last_T_flange)
        .def_readwrite("j2_j3_coupled", &DhChain::j2_j3_coupled)
        .def(
            "forward",
            [](const DhChain& c, const py::handle& q) { return cellframe::forward(c, vector_any(q, "joints")); },
            py::arg("joints"), "Forward kinematics of the chain (joints in degrees, one per joint).")
        .def(
            "link_frames",
            [](const DhChain& c, const py::handle& q) { return link_frames(c, vector_any(q, "joints")); },
            py::arg("joints"), "base_T_link_i for every joint, then base_T_flange (n + 1 poses).");
    m.def("dh_chain_of", &dh_chain_of, py::arg("robot"), py::arg("convention") = DhConvention::Modified,
          "The DH chain of a robot (same arm, same joint conventions, same base frame).");

    // ---- joint ↔ Cartesian (kinematics/representation.hpp) -------------------------------------
    m.def("to_cartesian", &to_cartesian, py::arg("robot"), py::arg("point"), py::arg("uframe"), py::arg("utool"),
          py::arg("frames"),
          "Joint → Cartesian (Eq. 4, 12): the joint point as a CartesianPoint in UF[uframe] with UT[utool], with its "
          "CONFIG.");
    m.def("to_joint", &to_joint, py::arg("robot"), py::arg("point"), py::arg("frames"),
          "Cartesian → joint by the point's CONFIG (Robot.solve of base_T_uf · uf_T_tool · (flange_T_tool)⁻¹).");
    m.def(
        "to_joint_nearest",
        [](const Robot& r, const CartesianPoint& p, const FrameTable& f, const py::handle& seed) {
            return to_joint_nearest(r, p, f, joints_of(seed, "seed"));
        },
        py::arg("robot"), py::arg("point"), py::arg("frames"), py::arg("seed"),
        "Cartesian → joint nearest a seed (the point's CONFIG is ignored).");

    // ---- motion (kinematics/motion.hpp) ---------------------------------------------------------
    py::class_<LspbProfile>(m, "LspbProfile", "A normalised LSPB profile s(t) from 0 to 1.")
        .def_static("plan", &LspbProfile::plan, py::arg("max_rate"), py::arg("max_accel"))
        .def_readonly("duration_s", &LspbProfile::duration_s)
        .def_readonly("blend_s", &LspbProfile::blend_s)
        .def_readonly("peak_rate", &LspbProfile::peak_rate)
        .def_readonly("accel", &LspbProfile::accel)
        .def(
            "position", [](const LspbProfile& p, double t) { return p.position(finite_arg(t, "t (s)")); }, py::arg("t"))
        .def(
            "velocity", [](const LspbProfile& p, double t) { return p.velocity(finite_arg(t, "t (s)")); }, py::arg("t"))
        .def(
            "acceleration", [](const LspbProfile& p, double t) { return p.acceleration(finite_arg(t, "t (s)")); },
            py::arg("t"));
    py::class_<JointSample>(m, "JointSample", "A sample of a joint trajectory: t, joints, velocities, accelerations.")
        .def_readonly("t_s", &JointSample::t_s)
        .def_property_readonly("q_deg", [](const JointSample& s) { return to_numpy(s.q_deg); })
        .def_property_readonly("qd_deg_s", [](const JointSample& s) { return to_numpy(s.qd_deg_s); })
        .def_property_readonly("qdd_deg_s2", [](const JointSample& s) { return to_numpy(s.qdd_deg_s2); });
    py::class_<JointMove>(m, "JointMove", "A planned J move: one LSPB profile shared by all joints.")
        .def_property_readonly("start_deg", [](const JointMove& j) { return to_numpy(j.start_deg); })
        .def_property_readonly("end_deg", [](const JointMove& j) { return to_numpy(j.end_deg); })
        .def_readonly("profile", &JointMove::profile)
        .def_property_readonly("duration_s", &JointMove::duration_s)
        .def(
            "at", [](const JointMove& mv, double t) { return mv.at(finite_arg(t, "t (s)")); }, py::arg("t"),
            "The state at time t (clamped to the move); NonFinite for NaN or infinity.")
        .def(
            "sample", [](const JointMove& j, double dt) { return sample(j, dt); }, py::arg("dt_s"),
            "Samples every dt_s seconds, including t = 0 and the end.");
    m.def(
        "plan_joint_move",
        [](const Robot& r, const py::handle& a, const py::handle& b, double speed) {
            return plan_joint_move(r, joints_of(a, "start"), joints_of(b, "end"), speed);
        },
        py::arg("robot"), py::arg("start_deg"), py::arg("end_deg"), py::arg("speed_percent"),
        "Plans 'J P[n] speed% FINE' (Table 1). Raises InvalidArgument for speed outside (0, 100], JointLimit.");
    py::class_<JointSegment>(m, "JointSegment", "A segment of a joint path: target, speed %, FINE (cnt=-1) or CNT.")
        .def(py::init([](const py::handle& target, double speed, int cnt) {
                 return JointSegment{joints_of(target, "target"), speed, cnt};
             }),
             py::arg("target_deg"), py::arg("speed_percent") = 100.0, py::arg("cnt") = -1)
        .def_readwrite("target_deg", &JointSegment::target_deg)
        .def_readwrite("speed_percent", &JointSegment::speed_percent)
        .def_readwrite("cnt", &JointSegment::cnt);
    py::class_<JointPath>(m, "JointPath", "A sequence of joint moves with FINE/CNT blending.")
        .def_readonly("moves", &JointPath::moves)
        .def_readonly("start_times_s", &JointPath::start_times_s)
        .def_property_readonly("duration_s", &JointPath::duration_s)
        .def(
            "at", [](const JointPath& p, double t) { return p.at(finite_arg(t, "t (s)")); }, py::arg("t"));
    m.def(
        "plan_joint_path",
        [](const Robot& r, const py::handle& start, const std::vector<JointSegment>& segs) {
            return plan_joint_path(r, joints_of(start, "start"), segs);
        },
        py::arg("robot"), py::arg("start_deg"), py::arg("segments"), "Plans a joint path through the segments.");

    py::class_<CartesianMoveOptions>(m, "CartesianMoveOptions", "Options of an L or C move.")
        .def(py::init([](double speed, double rot_speed, double accel, double rot_accel, double dt, const Pose& tool,
                         const SingularityThresholds& sing, bool check_speed) {
                 CartesianMoveOptions o;
                 o.speed_mm_s = speed;
                 o.rotation_speed_deg_s = rot_speed;
                 o.accel_mm_s2 = accel;
                 o.rotation_accel_deg_s2 = rot_accel;
                 o.dt_s = dt;
                 o.flange_T_tool = tool;
                 o.singularity = sing;
                 o.check_joint_speed = check_speed;
                 return o;
             }),
             py::arg("speed_mm_s") = 100.0, py::arg("rotation_speed_deg_s") = 90.0, py::arg("accel_mm_s2") = 1000.0,
             py::arg("rotation_accel_deg_s2") = 450.0, py::arg("dt_s") = 0.008, py::arg("flange_T_tool") = Pose(),
             py::arg("singularity") = SingularityThresholds{}, py::arg("check_joint_speed") = true)
        .def_readwrite("speed_mm_s", &CartesianMoveOptions::speed_mm_s)
        .def_readwrite("rotation_speed_deg_s", &CartesianMoveOptions::rotation_speed_deg_s)
        .def_readwrite("accel_mm_s2", &CartesianMoveOptions::accel_mm_s2)
        .def_readwrite("rotation_accel_deg_s2", &CartesianMoveOptions::rotation_accel_deg_s2)
        .def_readwrite("dt_s", &CartesianMoveOptions::dt_s)
        .def_readwrite("flange_T_tool", &CartesianMoveOptions::flange_T_tool)
        .def_readwrite("singularity", &CartesianMoveOptions::singularity)
        .def_readwrite("check_joint_speed", &CartesianMoveOptions::check_joint_speed);
    py::class_<PathSample>(m, "PathSample", "An interpolated point of a Cartesian move.")
        .def_readonly("t_s", &PathSample::t_s)
        .def_readonly("s", &PathSample::s)
        .def_readonly("base_T_tool", &PathSample::base_T_tool)
        .def_property_readonly("q_deg", [](const PathSample& p) { return to_numpy(p.q_deg); });
    py::class_<MoveProblem>(m, "MoveProblem", "Where a Cartesian move fails: code, index, time, pose, message.")
        .def_property_readonly(
            "code", [](const MoveProblem& p) { return std::string(to_string(p.code)); },
            "'Unreachable', 'Singular' or 'JointLimit'.")
        .def_readonly("index", &MoveProblem::index)
        .def_readonly("t_s", &MoveProblem::t_s)
        .def_readonly("s", &MoveProblem::s)
        .def_readonly("base_T_tool", &MoveProblem::base_T_tool)
        .def_readonly("message", &MoveProblem::message)
        .def("__repr__", [](const MoveProblem& p) {
            return "MoveProblem(" + std::string(to_string(p.code)) + ": " + p.message + ")";
        });
    py::class_<CartesianMove>(m, "CartesianMove",
                              "A checked Cartesian move: the samples up to the last good point and the first problem.")
        .def_readonly("samples", &CartesianMove::samples)
        .def_readonly("problem", &CartesianMove::problem)
        .def_readonly("duration_s", &CartesianMove::duration_s)
        .def_property_readonly("ok", &CartesianMove::ok)
        .def("require_ok", &CartesianMove::require_ok, "Raises cellframe.Error (the problem's code) when not ok.")
        .def_property_readonly(
            "joints",
            [](const CartesianMove& mv) {
                std::vector<Joints> rows;
                rows.reserve(mv.samples.size());
                for (const auto& s : mv.samples) rows.push_back(s.q_deg);
                return joints_rows(rows);
            },
            "The joints of every sample, (N, 6) deg.")
        .def_property_readonly(
            "times",
            [](const CartesianMove& mv) {
                std::vector<double> t;
                t.reserve(mv.samples.size());
                for (const auto& s : mv.samples) t.push_back(s.t_s);
                return to_numpy(t);
            },
            "The time of every sample, (N,) s.");
    m.def(
        "plan_linear_move",
        [](const Robot& r, const py::handle& start, const Pose& end, const CartesianMoveOptions& o) {
            return plan_linear_move(r, joints_of(start, "start"), end, o);
        },
        py::arg("robot"), py::arg("start_deg"), py::arg("base_T_tool_end"), py::arg("options") = CartesianMoveOptions{},
        "Plans and checks 'L P[n] speed FINE': IK at every interpolated point; the result lists the points and the "
        "first that is unreachable, singular, changes configuration, or exceeds a joint limit or speed.");
    py::class_<CircleArc>(m, "CircleArc", "The circle through three points.")
        .def_property_readonly("centre", [](const CircleArc& c) { return to_numpy(c.centre); })
        .def_readonly("radius_mm", &CircleArc::radius_mm)
        .def_property_readonly("u", [](const CircleArc& c) { return to_numpy(c.u); })
        .def_property_readonly("v", [](const CircleArc& c) { return to_numpy(c.v); })
        .def_readonly("angle_via", &CircleArc::angle_via)
        .def_readonly("angle_end", &CircleArc::angle_end)
        .def(
            "point", [](const CircleArc& c, double a) { return to_numpy(c.point(finite_arg(a, "angle (rad)"))); },
            py::arg("angle"));
    m.def(
        "circle_through",
        [](const py::handle& p0, const py::handle& p1, const py::handle& p2, double min_d) {
            if (!(finite_arg(min_d, "min_distance_mm") >= 0.0)) {
                throw Error(ErrorCode::InvalidArgument,
                            "min_distance_mm is " + format_number(min_d, 6) + ": it must be >= 0");
            }
            return circle_through(vector3(p0, "p0"), vector3(p1, "p1"), vector3(p2, "p2"), min_d);
        },
        py::arg("p0"), py::arg("p1"), py::arg("p2"), py::arg("min_distance_mm") = 1e-3,
        "The arc from p0 through p1 to p2 (mm). Raises CoincidentPoints or CollinearPoints.");
    m.def(
        "plan_circular_move",
        [](const Robot& r, const py::handle& start, const Pose& via, const Pose& end, const CartesianMoveOptions& o) {
            return plan_circular_move(r, joints_of(start, "start"), via, end, o);
        },
        py::arg("robot"), py::arg("start_deg"), py::arg("base_T_tool_via"), py::arg("base_T_tool_end"),
        py::arg("options") = CartesianMoveOptions{}, "Plans and checks 'C P[via] P[end] speed FINE'.");
}

}  // namespace cellframe::python
