// TEMPORARY (issue 15, branch py-apps): minimal Python classes for the core types the application
// bindings take as arguments: Robot (with the presets through cellframe._testing_robot(name)),
// Config, CartesianPoint, JointPoint, FrameTable, PositionRegister. Each is registered ONLY when
// bind_core has not registered the C++ type already (is_registered<T>()), so after the merge with
// py-core's bindings this file registers nothing and is to be deleted (with its call in
// bind_apps.cpp and its declaration in bind_apps.hpp).

#include <cellframe/frames/frame_table.hpp>
#include <cellframe/frames/point.hpp>
#include <cellframe/kinematics/robot.hpp>
#include <cellframe/kinematics/robots.hpp>

#include <pybind11/stl.h>

#include <string>

#include "bind_apps.hpp"
#include "convert.hpp"

namespace cellframe::python {

void bind_apps_robot_stub(py::module_& m) {
    if (!is_registered<Config>()) {
        py::class_<Config>(m, "Config", "FANUC CONFIG (stub of the application bindings)")
            .def(py::init<>())
            .def(py::init([](const std::string& text) { return Config::parse(text); }), py::arg("text"))
            .def_static("parse", &Config::parse, py::arg("text"))
            .def("to_string", &Config::to_string)
            .def("__str__", &Config::to_string)
            .def("__repr__", [](const Config& c) { return "Config('" + c.to_string() + "')"; })
            .def("__eq__", [](const Config& a, const Config& b) { return a == b; });
    }
    if (!is_registered<CartesianPoint>()) {
        py::class_<CartesianPoint>(m, "CartesianPoint", "A Cartesian robot point (stub of the application bindings)")
            .def(py::init([](const Pose& uf_T_tool, int uframe, int utool, const Config& config,
                             std::vector<double> extended_axes, std::string comment) {
                     return CartesianPoint{uf_T_tool,         uframe, utool, config, std::move(extended_axes),
                                           std::move(comment)};
                 }),
                 py::arg("uf_T_tool"), py::arg("uframe") = 0, py::arg("utool") = 0, py::arg("config") = Config{},
                 py::arg("extended_axes") = std::vector<double>{}, py::arg("comment") = std::string{})
            .def_readwrite("uf_T_tool", &CartesianPoint::uf_T_tool)
            .def_readwrite("uframe", &CartesianPoint::uframe)
            .def_readwrite("utool", &CartesianPoint::utool)
            .def_readwrite("config", &CartesianPoint::config)
            .def_readwrite("extended_axes", &CartesianPoint::extended_axes)
            .def_readwrite("comment", &CartesianPoint::comment);
    }
    if (!is_registered<JointPoint>()) {
        py::class_<JointPoint>(m, "JointPoint", "A joint robot point (stub of the application bindings)")
            .def(py::init([](std::vector<double> joints, std::vector<double> extended_axes, std::string comment) {
                     return JointPoint{std::move(joints), std::move(extended_axes), std::move(comment)};
                 }),
                 py::arg("joints"), py::arg("extended_axes") = std::vector<double>{},
                 py::arg("comment") = std::string{})
            .def_readwrite("joints", &JointPoint::joints)
            .def_readwrite("extended_axes", &JointPoint::extended_axes)
            .def_readwrite("comment", &JointPoint::comment);
    }
    if (!is_registered<FrameTable>()) {
        py::class_<FrameTable>(m, "FrameTable", "UFRAME[1..9] and UTOOL[1..10] (stub of the application bindings)")
            .def(py::init<>())
            .def("uframe", &FrameTable::uframe, py::arg("i"))
            .def("utool", &FrameTable::utool, py::arg("k"))
            .def("set_uframe", py::overload_cast<int, const Pose&>(&FrameTable::set_uframe), py::arg("i"),
                 py::arg("base_T_uf"))
            .def("set_utool", py::overload_cast<int, const Pose&>(&FrameTable::set_utool), py::arg("k"),
                 py::arg("flange_T_tool"));
    }
    if (!is_registered<PositionRegister>()) {
        py::class_<PositionRegister>(m, "PositionRegister", "A position register (stub of the application bindings)")
            .def(py::init<>())
            .def_static("cartesian", &PositionRegister::cartesian, py::arg("value"), py::arg("config") = Config{},
                        py::arg("extended_axes") = std::vector<double>{})
            .def_static("joint", &PositionRegister::joint, py::arg("joints"))
            .def("is_cartesian", &PositionRegister::is_cartesian)
            .def("pose", &PositionRegister::pose);
    }
    if (!is_registered<Robot>()) {
        py::class_<Robot>(m, "Robot", "A 6-axis arm (stub of the application bindings)")
            .def_property_readonly("name", [](const Robot& r) { return r.model().name; })
            .def(
                "forward", [](const Robot& r, const ArrayLike& q) { return r.forward(joints_one(q, "q_deg")); },
                py::arg("q_deg"))
            .def(
                "solve",
                [](const Robot& r, const Pose& base_T_flange, const Config& c) {
                    return np_joints(r.solve(base_T_flange, c));
                },
                py::arg("base_T_flange"), py::arg("config"))
            .def(
                "config_of", [](const Robot& r, const ArrayLike& q) { return r.config_of(joints_one(q, "q_deg")); },
                py::arg("q_deg"))
            .def(
                "singularity_distances",
                [](const Robot& r, const ArrayLike& q) {
                    const SingularityDistances d = r.singularity_distances(joints_one(q, "q_deg"));
                    return py::make_tuple(d.wrist_deg, d.shoulder_mm, d.elbow_deg);
                },
                py::arg("q_deg"));
        m.def(
            "_testing_robot",
            [](const std::string& name) {
                if (name == "lrmate200id") return robots::fanuc_lrmate_200id();
                if (name == "m10ia") return robots::fanuc_m10ia();
                if (name == "r2000ic165f") return robots::fanuc_r2000ic_165f();
                throw Error(ErrorCode::NotFound,
                            "no robot preset '" + name + "'; the presets are lrmate200id, m10ia, r2000ic165f");
            },
            py::arg("name"), "A robot preset (stub of the application bindings, until bind_core binds the robots).");
    }
}

}  // namespace cellframe::python
