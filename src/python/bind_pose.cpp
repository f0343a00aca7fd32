// cellframe.Pose and cellframe.Xyzwpr.

#include <cellframe/core/format.hpp>
#include <cellframe/core/pose.hpp>

#include <pybind11/numpy.h>
#include <pybind11/operators.h>

#include <string>

#include "bindings.hpp"
#include "convert.hpp"

namespace cellframe::python {

namespace {

py::array_t<double> to_numpy(const Eigen::Matrix4d& M) {
    py::array_t<double> a({4, 4});
    auto v = a.mutable_unchecked<2>();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) v(r, c) = M(r, c);
    return a;
}

py::array_t<double> to_numpy(const Eigen::Vector3d& p) {
    py::array_t<double> a(3);
    auto v = a.mutable_unchecked<1>();
    for (int i = 0; i < 3; ++i) v(i) = p(i);
    return a;
}

std::string repr(const Xyzwpr& v) {
    return "Xyzwpr(x=" + format_number(v.x, 3) + ", y=" + format_number(v.y, 3) + ", z=" + format_number(v.z, 3) +
           ", w=" + format_number(v.w, 3) + ", p=" + format_number(v.p, 3) + ", r=" + format_number(v.r, 3) + ")";
}

}  // namespace

void bind_pose(py::module_& m) {
    py::class_<Xyzwpr>(m, "Xyzwpr",
                       "FANUC Cartesian coordinates: x, y, z in mm; w, p, r in degrees about the fixed X, Y, Z axes, "
                       "R = Rz(r)·Ry(p)·Rx(w).")
        .def(py::init(
                 [](double x, double y, double z, double w, double p, double r) { return Xyzwpr{x, y, z, w, p, r}; }),
             py::arg("x") = 0.0, py::arg("y") = 0.0, py::arg("z") = 0.0, py::arg("w") = 0.0, py::arg("p") = 0.0,
             py::arg("r") = 0.0)
        .def_readwrite("x", &Xyzwpr::x, "mm")
        .def_readwrite("y", &Xyzwpr::y, "mm")
        .def_readwrite("z", &Xyzwpr::z, "mm")
        .def_readwrite("w", &Xyzwpr::w, "deg, about the fixed X axis")
        .def_readwrite("p", &Xyzwpr::p, "deg, about the fixed Y axis")
        .def_readwrite("r", &Xyzwpr::r, "deg, about the fixed Z axis")
        .def("__iter__", [](const Xyzwpr& v) { return py::iter(py::make_tuple(v.x, v.y, v.z, v.w, v.p, v.r)); })
        .def("__len__", [](const Xyzwpr&) { return 6; })
        .def(py::self == py::self)
        .def("__repr__", [](const Xyzwpr& v) { return repr(v); });

    py::class_<Pose>(m, "Pose",
                     "A rigid transform a_T_b (frame b expressed in frame a), lengths in mm. a_T_b @ b_T_c == a_T_c, "
                     "a_T_b @ b_p == a_p.")
        .def(py::init<>(), "The identity.")
        .def_static("identity", &Pose::identity, "The identity.")
        .def_static(
            "from_xyzwpr",
            [](double x, double y, double z, double w, double p, double r) {
                return Pose::from_xyzwpr({x, y, z, w, p, r});
            },
            py::arg("x"), py::arg("y"), py::arg("z"), py::arg("w"), py::arg("p"), py::arg("r"),
            "From FANUC x, y, z (mm), w, p, r (deg): R = Rz(r)·Ry(p)·Rx(w).")
        .def_static(
            "from_matrix", [](const py::handle& M) { return Pose::from_matrix(matrix4(M, "from_matrix(M)")); },
            py::arg("M"), "From a rigid 4x4 homogeneous matrix (refused, NotRigid, when it is not one).")
        .def_static(
            "from_translation", [](const py::handle& t) { return Pose::from_translation(vector3(t, "translation")); },
            py::arg("t"), "A pure translation (mm).")
        .def("xyzwpr", &Pose::xyzwpr,
             "FANUC x, y, z (mm), w, p, r (deg), canonical: w, r in (-180, 180], p in [-90, 90].")
        .def(
            "matrix", [](const Pose& T) { return to_numpy(T.matrix()); }, "The 4x4 homogeneous matrix (numpy).")
        .def_property_readonly(
            "translation", [](const Pose& T) { return to_numpy(T.translation()); }, "The translation (mm), numpy (3,).")
        .def("inverse", &Pose::inverse, "b_T_a from a_T_b.")
        .def(
            "__matmul__", [](const Pose& a, const Pose& b) { return a * b; }, py::is_operator())
        .def(
            "__matmul__", [](const Pose& a, const py::handle& p) { return to_numpy(a * vector3(p, "point")); },
            py::is_operator())
        .def("is_near", &Pose::is_near, py::arg("other"), py::arg("mm_tol"), py::arg("deg_tol"),
             "Translation within mm_tol and rotation within deg_tol.")
        .def("__repr__", [](const Pose& T) { return "Pose(" + repr(T.xyzwpr()).substr(7); });
}

}  // namespace cellframe::python
