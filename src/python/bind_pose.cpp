// cellframe.Pose and cellframe.Xyzwpr, the distances and interpolation of core/pose.hpp, and the
// vectorised point transforms (Pose @ N×3, transform_points, matrices_from_xyzwpr, ...).

#include <cellframe/core/format.hpp>
#include <cellframe/core/pose.hpp>
#include <cellframe/core/tolerances.hpp>

#include <pybind11/numpy.h>
#include <pybind11/operators.h>
#include <pybind11/stl.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "convert.hpp"

namespace cellframe::python {

namespace {

std::string repr(const Xyzwpr& v) {
    return "Xyzwpr(x=" + format_number(v.x, 3) + ", y=" + format_number(v.y, 3) + ", z=" + format_number(v.z, 3) +
           ", w=" + format_number(v.w, 3) + ", p=" + format_number(v.p, 3) + ", r=" + format_number(v.r, 3) + ")";
}

Xyzwpr xyzwpr_of(const py::handle& obj, const char* what) {
    if (py::isinstance<Xyzwpr>(obj)) return obj.cast<Xyzwpr>();
    const auto v = vector_n<6>(obj, what, "x, y, z in mm, w, p, r in degrees");
    return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

/// out[i] = R·p[i] + t for n points (x, y, z rows), refusing non-finite input and coordinates
/// beyond ±tol::max_length_mm (1 km, the library's plausibility limit: Error(OutOfRange)), checked
/// in the same pass — one comparison per value, false for NaN too — so that no output can
/// overflow to infinity or NaN (|R·p + t| ≤ √3·1e6 + 1e6 mm). With out == nullptr only the check
/// runs (before writing into an `out` that may be the input).
void transform_rows(const Pose& T, const double* in, double* out, py::ssize_t n, bool translate, const char* what) {
    const Eigen::Matrix3d& R = T.rotation();
    const Eigen::Vector3d t = translate ? T.translation() : Eigen::Vector3d::Zero();
    const double r00 = R(0, 0), r01 = R(0, 1), r02 = R(0, 2), r10 = R(1, 0), r11 = R(1, 1), r12 = R(1, 2),
                 r20 = R(2, 0), r21 = R(2, 1), r22 = R(2, 2), t0 = t(0), t1 = t(1), t2 = t(2);
    constexpr double limit = tol::max_length_mm;
    bool plausible = true;
    if (out == nullptr) {  // only the check
        for (py::ssize_t i = 0; i < 3 * n; ++i) plausible &= std::abs(in[i]) <= limit;
        n = plausible ? 0 : n;
    }
    for (py::ssize_t i = 0; out != nullptr && i < n; ++i) {
        const double x = in[3 * i], y = in[3 * i + 1], z = in[3 * i + 2];
        plausible &= (std::abs(x) <= limit) & (std::abs(y) <= limit) & (std::abs(z) <= limit);
        out[3 * i] = r00 * x + r01 * y + r02 * z + t0;
        out[3 * i + 1] = r10 * x + r11 * y + r12 * z + t1;
        out[3 * i + 2] = r20 * x + r21 * y + r22 * z + t2;
    }
    if (!plausible) {
        for (py::ssize_t i = 0; i < n; ++i) {
            for (int j = 0; j < 3; ++j) {
                const double v = in[3 * i + j];
                const std::string where = std::string(what) + ": row " + std::to_string(i) + ", " + "xyz"[j] + " is ";
                if (!std::isfinite(v)) {
                    throw Error(ErrorCode::NonFinite, where +
                                                          (std::isnan(v) ? "NaN" : (v > 0 ? "infinity" : "-infinity")) +
                                                          "; every coordinate must be a finite number (mm)");
                }
                if (std::abs(v) > limit) {
                    throw Error(ErrorCode::OutOfRange, where + format_number(v, 3) +
                                                           " mm, beyond the plausibility limit of ±1e6 mm "
                                                           "(tol::max_length_mm, 1 km): check the value and its unit");
                }
            }
        }
    }
}

py::array_t<double> transform_points_impl(const Pose& T, const py::handle& points, bool translate, const char* what) {
    const Stack s = stack_of(points, {3}, what, "x, y, z in mm");
    py::array_t<double> out = s.single ? new_array({3}) : new_array({s.count, 3});
    double* o = out.mutable_data();
    {
        // The loop touches no Python object: other Python threads run meanwhile.
        py::gil_scoped_release release;
        transform_rows(T, s.array.data(), o, s.count, translate, what);
    }
    return out;
}

/// The C++ loop the benchmark compares with (tests/benchmarks/bench_python.py): the same points as
/// std::vector<Eigen::Vector3d>, out[i] = T * p[i] with Pose::operator*, best of `repeats` runs;
/// seconds per point.
double bench_transform_points_cpp(const Pose& T, const py::handle& points, int repeats) {
    const Stack s = stack_of(points, {3}, "points", "x, y, z in mm");
    std::vector<Eigen::Vector3d> in(static_cast<std::size_t>(s.count)), out(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
        const double* d = s.item(static_cast<py::ssize_t>(i), 3);
        in[i] = Eigen::Vector3d(d[0], d[1], d[2]);
    }
    double best = std::numeric_limits<double>::infinity();
    for (int r = 0; r < repeats; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        for (std::size_t i = 0; i < in.size(); ++i) out[i] = T * in[i];
        const auto t1 = std::chrono::steady_clock::now();
        // keep the result observable
        volatile double sink = out.empty() ? 0.0 : out[in.size() / 2](0);
        (void)sink;
        best = std::min(best, std::chrono::duration<double>(t1 - t0).count());
    }
    return best / static_cast<double>(std::max<py::ssize_t>(s.count, 1));
}

Pose pose_from_row(const double* d, py::ssize_t row, bool single, const char* what) {
    const Xyzwpr v{d[0], d[1], d[2], d[3], d[4], d[5]};
    try {
        return Pose::from_xyzwpr(v);
    } catch (const Error& e) {
        if (single) throw;
        throw Error(e.code(), std::string(what) + ", row " + std::to_string(row) + ": " + e.what());
    }
}

}  // namespace

/// A Pose from a Python value: a Pose, or a 4×4 matrix (checked rigid).
Pose pose_of(const py::handle& obj, const char* what) {
    if (py::isinstance<Pose>(obj)) return obj.cast<Pose>();
    return Pose::from_matrix(matrix4(obj, what));
}

void bind_pose(py::module_& m) {
    py::class_<Xyzwpr>(m, "Xyzwpr",
                       "FANUC Cartesian coordinates (chapter Eq. 3): x, y, z in mm; w, p, r in degrees about the fixed "
                       "X, Y, Z axes, R = Rz(r)·Ry(p)·Rx(w). Iterable (x, y, z, w, p, r), so numpy.array(v) works.")
        .def(py::init(
                 [](double x, double y, double z, double w, double p, double r) { return Xyzwpr{x, y, z, w, p, r}; }),
             py::arg("x") = 0.0, py::arg("y") = 0.0, py::arg("z") = 0.0, py::arg("w") = 0.0, py::arg("p") = 0.0,
             py::arg("r") = 0.0)
        .def_static(
            "from_array", [](const py::handle& v) { return xyzwpr_of(v, "Xyzwpr.from_array(v)"); }, py::arg("v"),
            "From 6 values (x, y, z mm, w, p, r deg): a list, tuple or numpy array of shape (6,).")
        .def_readwrite("x", &Xyzwpr::x, "mm")
        .def_readwrite("y", &Xyzwpr::y, "mm")
        .def_readwrite("z", &Xyzwpr::z, "mm")
        .def_readwrite("w", &Xyzwpr::w, "deg, about the fixed X axis")
        .def_readwrite("p", &Xyzwpr::p, "deg, about the fixed Y axis")
        .def_readwrite("r", &Xyzwpr::r, "deg, about the fixed Z axis")
        .def("__iter__", [](const Xyzwpr& v) { return py::iter(py::make_tuple(v.x, v.y, v.z, v.w, v.p, v.r)); })
        .def("__len__", [](const Xyzwpr&) { return 6; })
        .def("__getitem__",
             [](const Xyzwpr& v, py::ssize_t i) {
                 const double a[6] = {v.x, v.y, v.z, v.w, v.p, v.r};
                 if (i < 0) i += 6;
                 if (i < 0 || i >= 6) throw py::index_error("Xyzwpr index out of range (0..5: x, y, z, w, p, r)");
                 return a[i];
             })
        .def(
            "to_array",
            [](const Xyzwpr& v) {
                return to_numpy(std::array<double, 6>{v.x, v.y, v.z, v.w, v.p, v.r});
            },
            "numpy array (6,): x, y, z, w, p, r.")
        .def(py::self == py::self)
        .def("__hash__", [](const Xyzwpr& v) { return py::hash(py::make_tuple(v.x, v.y, v.z, v.w, v.p, v.r)); })
        .def("__repr__", [](const Xyzwpr& v) { return repr(v); })
        .def("__str__", [](const Xyzwpr& v) { return format_xyzwpr(v); })
        .def(py::pickle([](const Xyzwpr& v) { return py::make_tuple(v.x, v.y, v.z, v.w, v.p, v.r); },
                        [](const py::tuple& t) {
                            if (t.size() != 6)
                                throw Error(ErrorCode::SizeMismatch, "Xyzwpr: pickled state is not 6 values");
                            return Xyzwpr{t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>(),
                                          t[3].cast<double>(), t[4].cast<double>(), t[5].cast<double>()};
                        }));

    py::class_<Pose>(m, "Pose",
                     "A rigid transform a_T_b: the pose of frame b expressed in frame a (rotation and translation in "
                     "mm), so that a_T_b @ b_T_c == a_T_c and a_T_b @ b_p == a_p. Always finite and rigid: every "
                     "factory checks its input (cellframe.Error NonFinite, NotRigid, OutOfRange beyond 1e6 mm).")
        .def(py::init<>(), "The identity.")
        .def(py::init([](const py::handle& M) { return pose_of(M, "Pose(M)"); }), py::arg("M"),
             "From another Pose or a rigid 4x4 matrix (as from_matrix).")
        .def_static("identity", &Pose::identity, "The identity.")
        .def_static(
            "from_xyzwpr",
            [](double x, double y, double z, double w, double p, double r) {
                return Pose::from_xyzwpr({x, y, z, w, p, r});
            },
            py::arg("x"), py::arg("y"), py::arg("z"), py::arg("w"), py::arg("p"), py::arg("r"),
            "From FANUC x, y, z (mm), w, p, r (deg), chapter Eq. 2-3: translation (x, y, z), rotation "
            "Rz(r)·Ry(p)·Rx(w); any angle (wrapped). Raises cellframe.Error NonFinite for NaN or infinity, "
            "OutOfRange beyond 1e6 mm or 1e6 deg.")
        .def_static(
            "from_xyzwpr", [](const py::handle& v) { return Pose::from_xyzwpr(xyzwpr_of(v, "from_xyzwpr(v)")); },
            py::arg("v"), "From an Xyzwpr or 6 values (x, y, z, w, p, r).")
        .def_static(
            "from_matrix", [](const py::handle& M) { return Pose::from_matrix(matrix4(M, "from_matrix(M)")); },
            py::arg("M"),
            "From a 4x4 homogeneous matrix that must already be rigid: RᵀR = I, det R = +1, last row 0 0 0 1 "
            "(within the library's tolerances). Raises cellframe.Error NotRigid stating the deviation found; for "
            "noisy matrices use project_from_matrix.")
        .def_static(
            "project_from_matrix",
            [](const py::handle& M) { return Pose::project_from_matrix(matrix4(M, "project_from_matrix(M)")); },
            py::arg("M"),
            "The nearest rigid transform to a noisy 4x4 matrix (SVD projection of the rotation, translation "
            "kept, last row ignored). Raises NotRigid when the 3x3 block is too far from a rotation to mean one.")
        .def_static(
            "from_rotation_translation",
            [](const py::handle& R, const py::handle& t) {
                return Pose::from_rotation_translation(matrix3(R, "rotation"), vector3(t, "translation"));
            },
            py::arg("R"), py::arg("t"), "From a 3x3 rotation matrix and a translation (mm), checked as from_matrix.")
        .def_static(
            "from_translation", [](const py::handle& t) { return Pose::from_translation(vector3(t, "translation")); },
            py::arg("t"), "A pure translation (mm).")
        .def_static(
            "from_quaternion",
            [](const py::handle& q, const py::handle& t) {
                const auto v = vector_n<4>(q, "quaternion", "w, x, y, z: scalar part first");
                return Pose::from_quaternion(Eigen::Quaterniond(v[0], v[1], v[2], v[3]), vector3(t, "translation"));
            },
            py::arg("q"), py::arg("t") = std::array<double, 3>{0.0, 0.0, 0.0},
            "From a quaternion q = (w, x, y, z) -- scalar part FIRST (as Eigen and ABB; scipy's as_quat() is "
            "(x, y, z, w)) -- not necessarily of norm 1, and a translation (mm). Raises InvalidArgument for the "
            "zero quaternion.")
        .def("xyzwpr", &Pose::xyzwpr,
             "FANUC x, y, z (mm), w, p, r (deg) of this pose, canonical: w, r in (-180, 180], p in [-90, 90]. At the "
             "gimbal lock (cos p < 1e-9 class tolerance) p = ±90 exactly, w = 0 and the whole rotation goes into r.")
        .def(
            "xyzwpr_near",
            [](const Pose& T, const py::handle& reference) {
                return T.xyzwpr_near(xyzwpr_of(reference, "xyzwpr_near(reference)"));
            },
            py::arg("reference"),
            "The W, P, R equivalent to this rotation nearest the reference's (x, y, z are this pose's): the branch "
            "(w±180, 180-p, r±180) and the side of ±180 the reference has; P may lie beyond ±90. The .LS edits "
            "write changed points this way.")
        .def(
            "matrix", [](const Pose& T) { return to_numpy(T.matrix()); },
            "The homogeneous 4x4 matrix [n o a p; 0 0 0 1] of Eq. 1 (numpy copy).")
        .def_property_readonly(
            "rotation", [](const Pose& T) { return to_numpy(T.rotation()); },
            "The 3x3 rotation (columns n, o, a of Eq. 1), numpy copy.")
        .def_property_readonly(
            "translation", [](const Pose& T) { return to_numpy(T.translation()); }, "The translation (mm), numpy (3,).")
        .def(
            "quaternion",
            [](const Pose& T) {
                const Eigen::Quaterniond q = T.quaternion();
                return to_numpy(std::array<double, 4>{q.w(), q.x(), q.y(), q.z()});
            },
            "The rotation as a unit quaternion (w, x, y, z), scalar part first, w >= 0 (numpy (4,)).")
        .def("inverse", &Pose::inverse, "b_T_a from a_T_b.")
        .def(
            "rotate",
            [](const Pose& T, const py::handle& v) { return transform_points_impl(T, v, false, "rotate(v)"); },
            py::arg("v"), "Rotates directions without translating: a_R_b @ b_v, for shape (3,) or (N, 3).")
        .def(
            "__matmul__", [](const Pose& a, const Pose& b) { return a * b; }, py::is_operator(),
            "a_T_b @ b_T_c == a_T_c.")
        .def(
            "__matmul__",
            [](const Pose& a, const py::handle& p) { return transform_points_impl(a, p, true, "Pose @ points"); },
            py::is_operator(),
            "a_T_b @ b_p == a_p: a point (3,) or N points (N, 3) in mm; returns the same shape. The loop is in C++.")
        .def("is_near", &Pose::is_near, py::arg("other"), py::arg("mm_tol"), py::arg("deg_tol"),
             "True when the translations differ by at most mm_tol (mm) and the relative rotation by at most deg_tol "
             "(deg). There is deliberately no default tolerance.")
        .def(
            "__eq__",
            [](const Pose& a, const py::object& b) {
                if (!py::isinstance<Pose>(b)) return false;
                const Pose& o = b.cast<const Pose&>();
                return a.rotation() == o.rotation() && a.translation() == o.translation();
            },
            "Exact equality of every coefficient (for computed poses use is_near with a tolerance).")
        .def("__ne__",
             [](const Pose& a, const py::object& b) {
                 if (!py::isinstance<Pose>(b)) return true;
                 const Pose& o = b.cast<const Pose&>();
                 return !(a.rotation() == o.rotation() && a.translation() == o.translation());
             })
        .def("__hash__",
             [](const Pose& T) {
                 const Eigen::Matrix4d M = T.matrix();
                 return py::hash(py::bytes(reinterpret_cast<const char*>(M.data()), sizeof(double) * 16));
             })
        .def("__copy__", [](const Pose& T) { return T; })
        .def("__deepcopy__", [](const Pose& T, const py::object&) { return T; })
        .def("__repr__", [](const Pose& T) { return "Pose(" + repr(T.xyzwpr()).substr(7); })
        .def("__str__", [](const Pose& T) { return "Pose(" + repr(T.xyzwpr()).substr(7); })
        .def(py::pickle(
            [](const Pose& T) {
                const Eigen::Matrix4d M = T.matrix();
                py::list rows;
                for (int r = 0; r < 3; ++r) rows.append(py::make_tuple(M(r, 0), M(r, 1), M(r, 2), M(r, 3)));
                return py::tuple(rows);
            },
            [](const py::tuple& t) {
                if (t.size() != 3)
                    throw Error(ErrorCode::SizeMismatch, "Pose: pickled state is not 3 rows of 4 values");
                Eigen::Matrix3d R;
                Eigen::Vector3d p;
                for (int r = 0; r < 3; ++r) {
                    const py::tuple row = t[static_cast<std::size_t>(r)].cast<py::tuple>();
                    for (int c = 0; c < 3; ++c) R(r, c) = row[static_cast<std::size_t>(c)].cast<double>();
                    p(r) = row[3].cast<double>();
                }
                return Pose::from_rotation_translation(R, p);
            }));

    m.def("translation_distance_mm", &translation_distance_mm, py::arg("a"), py::arg("b"),
          "Distance between the origins of two poses, mm.");
    m.def("rotation_distance_deg", &rotation_distance_deg, py::arg("a"), py::arg("b"),
          "Angle of the relative rotation between two poses, degrees in [0, 180] (accurate for small angles).");
    m.def("interpolate", &interpolate, py::arg("a"), py::arg("b"), py::arg("s"),
          "Translation linearly, rotation by slerp along the shortest arc; s = 0 gives a, s = 1 gives b.");
    m.def(
        "wrap_deg",
        [](double deg) {
            if (!(std::abs(deg) <= tol::max_angle_deg)) {  // false for NaN too
                throw Error(std::isfinite(deg) ? ErrorCode::OutOfRange : ErrorCode::NonFinite,
                            "wrap_deg: the angle is " + format_number(deg, 3) +
                                " deg: it must be finite and within ±1e6 deg (tol::max_angle_deg)");
            }
            return wrap_deg(deg);
        },
        py::arg("deg"), "Wraps an angle in degrees into (-180, 180]; NonFinite / OutOfRange beyond ±1e6 deg.");
    m.def(
        "format_number",
        [](double value, int decimals) {
            if (decimals < 0 || decimals > 17) {
                throw Error(ErrorCode::InvalidArgument,
                            "format_number: decimals is " + std::to_string(decimals) + ": it must lie within 0..17");
            }
            return format_number(value, decimals);
        },
        py::arg("value"), py::arg("decimals") = 3,
        "The library's number formatter: fixed notation with `decimals` decimals, never '-0.000'.");
    m.def(
        "format_xyzwpr",
        [](const py::handle& v, int decimals) {
            if (py::isinstance<Pose>(v)) return format_xyzwpr(v.cast<Pose>().xyzwpr(), decimals);
            return format_xyzwpr(xyzwpr_of(v, "format_xyzwpr(v)"), decimals);
        },
        py::arg("v"), py::arg("decimals") = 3,
        "'X 100.000 Y -20.500 Z 300.000 W 180.000 P 0.000 R 90.000': a Pose or Xyzwpr as a pendant shows it.");

    // ---- vectorised: the loops are in C++ -------------------------------------------------------
    m.def(
        "transform_points",
        [](const Pose& T, const py::handle& points, const py::object& out) -> py::object {
            if (out.is_none()) return transform_points_impl(T, points, true, "points");
            const Stack s = stack_of(points, {3}, "points", "x, y, z in mm");
            if (!py::isinstance<py::array_t<double>>(out)) {
                throw Error(ErrorCode::InvalidArgument, "out: expected a float64 numpy array, found a " +
                                                            std::string(py::str(out.get_type().attr("__name__"))));
            }
            auto o = py::reinterpret_borrow<py::array>(out);
            const bool same_shape =
                o.ndim() == s.array.ndim() && o.shape(0) == s.array.shape(0) && (o.ndim() == 1 || o.shape(1) == 3);
            if (o.dtype().kind() != 'f' || o.itemsize() != 8 || !(o.flags() & py::array::c_style) || !o.writeable() ||
                !same_shape) {
                throw Error(ErrorCode::SizeMismatch, "out: expected a writeable C-contiguous float64 array of shape " +
                                                         shape_text(s.array) + ", found dtype '" +
                                                         std::string(py::str(o.dtype())) + "' shape " + shape_text(o));
            }
            double* dst = static_cast<double*>(o.mutable_data());
            const double* src = s.array.data();
            const std::size_t n3 = 3 * static_cast<std::size_t>(s.count);
            // out may be the input itself, but not a shifted view of it: each row would read a row
            // already written
            if (dst != src && dst < src + n3 && src < dst + n3) {
                throw Error(ErrorCode::InvalidArgument,
                            "out: overlaps the input points without being the same array; give a separate array or "
                            "the input itself");
            }
            {
                py::gil_scoped_release release;
                // every row checked before the first is written: a refused input leaves `out` (which
                // may be the input) as it was
                transform_rows(T, src, nullptr, s.count, true, "points");
                transform_rows(T, src, dst, s.count, true, "points");
            }
            return out;
        },
        py::arg("a_T_b"), py::arg("points"), py::arg("out") = py::none(),
        "a_p = a_T_b @ b_p for N points: points of shape (N, 3) (or (3,)) in mm, float or int; returns a new float64 "
        "array of the same shape, or writes into `out` (a C-contiguous float64 array of that shape; it may be the "
        "input itself) and returns it. Raises cellframe.Error SizeMismatch for another shape, InvalidArgument for a "
        "non-numeric dtype, NonFinite naming the first row with NaN or infinity.");
    m.def(
        "matrices_from_xyzwpr",
        [](const py::handle& values) {
            const Stack s = stack_of(values, {6}, "xyzwpr", "x, y, z in mm, w, p, r in degrees");
            py::array_t<double> out = s.single ? new_array({4, 4}) : new_array({s.count, 4, 4});
            double* o = out.mutable_data();
            for (py::ssize_t i = 0; i < s.count; ++i) {
                const Eigen::Matrix4d M = pose_from_row(s.item(i, 6), i, s.single, "xyzwpr").matrix();
                for (int r = 0; r < 4; ++r)
                    for (int c = 0; c < 4; ++c) o[16 * i + 4 * r + c] = M(r, c);
            }
            return out;
        },
        py::arg("xyzwpr"),
        "N×6 FANUC x, y, z, w, p, r (mm, deg) → N×4×4 homogeneous matrices (a (6,) row gives one (4, 4)). Checked as "
        "Pose.from_xyzwpr; the error names the row.");
    m.def(
        "xyzwpr_from_matrices",
        [](const py::handle& matrices) {
            const Stack s = stack_of(matrices, {4, 4}, "matrices", "rigid homogeneous matrices");
            py::array_t<double> out = s.single ? new_array({6}) : new_array({s.count, 6});
            double* o = out.mutable_data();
            for (py::ssize_t i = 0; i < s.count; ++i) {
                require_finite_item(s, i, 16, "matrices");
                const double* d = s.item(i, 16);
                Eigen::Matrix4d M;
                for (int r = 0; r < 4; ++r)
                    for (int c = 0; c < 4; ++c) M(r, c) = d[4 * r + c];
                Pose T;
                try {
                    T = Pose::from_matrix(M);
                } catch (const Error& e) {
                    if (s.single) throw;
                    throw Error(e.code(), "matrices, row " + std::to_string(i) + ": " + e.what());
                }
                const Xyzwpr v = T.xyzwpr();
                const double vals[6] = {v.x, v.y, v.z, v.w, v.p, v.r};
                std::memcpy(o + 6 * i, vals, sizeof vals);
            }
            return out;
        },
        py::arg("matrices"),
        "N×4×4 rigid matrices → N×6 FANUC x, y, z, w, p, r (canonical, as Pose.xyzwpr). Each matrix is checked as "
        "Pose.from_matrix (NotRigid names the row).");
    m.def(
        "compose_xyzwpr",
        [](const Pose& left, const py::handle& values, const Pose& right) {
            const Stack s = stack_of(values, {6}, "xyzwpr", "x, y, z in mm, w, p, r in degrees");
            py::array_t<double> out = s.single ? new_array({6}) : new_array({s.count, 6});
            double* o = out.mutable_data();
            for (py::ssize_t i = 0; i < s.count; ++i) {
                const Xyzwpr v = (left * pose_from_row(s.item(i, 6), i, s.single, "xyzwpr") * right).xyzwpr();
                const double vals[6] = {v.x, v.y, v.z, v.w, v.p, v.r};
                std::memcpy(o + 6 * i, vals, sizeof vals);
            }
            return out;
        },
        py::arg("left"), py::arg("xyzwpr"), py::arg("right") = Pose(),
        "left @ P @ right for each row P of N×6 x, y, z, w, p, r (mm, deg); returns N×6 canonical values. A frame "
        "offset of taught points is compose_xyzwpr(O, points), a tool offset compose_xyzwpr(Pose(), points, right).");
    m.def("_bench_transform_points_cpp", &bench_transform_points_cpp, py::arg("a_T_b"), py::arg("points"),
          py::arg("repeats") = 5,
          "Benchmark support (tests/benchmarks/bench_python.py): seconds per point of the plain C++ loop "
          "out[i] = T * p[i] over std::vector<Eigen::Vector3d>, best of `repeats` runs.");
}

}  // namespace cellframe::python
