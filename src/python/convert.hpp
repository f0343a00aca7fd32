#pragma once
// Conversions between numpy / Python values and the library's types, shared by every
// src/python/bind_*.cpp. Every check raises cellframe.Error (a cellframe::Error) naming the
// argument, the shape or value found and what is expected: no NaN reaches the library, no wrong
// shape is guessed.

#include <cellframe/core/error.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

namespace cellframe::python {

namespace py = pybind11;

/// A float64 C-contiguous view of `obj` (a numpy array, a list, a tuple): the array itself when it
/// already is one, a converted copy otherwise. Refuses values that are not numbers (strings,
/// objects, complex) with InvalidArgument naming `what` and the dtype found.
inline py::array_t<double, py::array::c_style> as_float_array(const py::handle& obj, const char* what) {
    py::array a;
    try {
        a = py::array::ensure(obj);
    } catch (const py::error_already_set&) {
    }
    if (!a)
        throw Error(ErrorCode::InvalidArgument, std::string(what) + ": expected an array of numbers, found a " +
                                                    std::string(py::str(obj.get_type().attr("__name__"))));
    const char kind = a.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b') {
        throw Error(ErrorCode::InvalidArgument, std::string(what) + ": expected numbers (float or int), found dtype '" +
                                                    std::string(py::str(a.dtype())) + "'");
    }
    return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
}

/// The shape of `a` as text, "(4, 3)".
inline std::string shape_text(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
    return s + (a.ndim() == 1 ? ",)" : ")");
}

/// Refuses NaN and infinities in `a` (NonFinite, with the first index found).
inline void require_finite(const py::array_t<double, py::array::c_style>& a, const char* what) {
    const double* d = a.data();
    for (py::ssize_t i = 0; i < a.size(); ++i) {
        if (!std::isfinite(d[i])) {
            throw Error(ErrorCode::NonFinite, std::string(what) + ": element " + std::to_string(i) + " is " +
                                                  (std::isnan(d[i]) ? "NaN" : (d[i] > 0 ? "infinity" : "-infinity")) +
                                                  "; every value must be a finite number");
        }
    }
}

/// A 3-vector from a sequence or array of shape (3,), finite.
inline Eigen::Vector3d vector3(const py::handle& obj, const char* what) {
    auto a = as_float_array(obj, what);
    if (a.ndim() != 1 || a.shape(0) != 3) {
        throw Error(ErrorCode::SizeMismatch,
                    std::string(what) + ": expected 3 values (x, y, z in mm), found shape " + shape_text(a));
    }
    require_finite(a, what);
    return {a.data()[0], a.data()[1], a.data()[2]};
}

/// A 4×4 matrix from an array of shape (4, 4), finite.
inline Eigen::Matrix4d matrix4(const py::handle& obj, const char* what) {
    auto a = as_float_array(obj, what);
    if (a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4) {
        throw Error(ErrorCode::SizeMismatch,
                    std::string(what) + ": expected a 4x4 matrix, found shape " + shape_text(a));
    }
    require_finite(a, what);
    Eigen::Matrix4d M;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) M(r, c) = a.data()[4 * r + c];
    return M;
}

/// A 3×3 matrix from an array of shape (3, 3), finite.
inline Eigen::Matrix3d matrix3(const py::handle& obj, const char* what) {
    auto a = as_float_array(obj, what);
    if (a.ndim() != 2 || a.shape(0) != 3 || a.shape(1) != 3) {
        throw Error(ErrorCode::SizeMismatch,
                    std::string(what) + ": expected a 3x3 rotation matrix, found shape " + shape_text(a));
    }
    require_finite(a, what);
    Eigen::Matrix3d M;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) M(r, c) = a.data()[3 * r + c];
    return M;
}

/// N values from a sequence or array of shape (n,), finite: the values as a std::array.
template <std::size_t N>
std::array<double, N> vector_n(const py::handle& obj, const char* what, const char* help) {
    auto a = as_float_array(obj, what);
    if (a.ndim() != 1 || a.shape(0) != static_cast<py::ssize_t>(N)) {
        throw Error(ErrorCode::SizeMismatch, std::string(what) + ": expected " + std::to_string(N) + " values (" +
                                                 help + "), found shape " + shape_text(a));
    }
    require_finite(a, what);
    std::array<double, N> v{};
    for (std::size_t i = 0; i < N; ++i) v[i] = a.data()[i];
    return v;
}

/// Any number of values from a sequence or 1-D array, finite (joint values, extended axes).
inline std::vector<double> vector_any(const py::handle& obj, const char* what) {
    auto a = as_float_array(obj, what);
    if (a.ndim() != 1) {
        throw Error(ErrorCode::SizeMismatch,
                    std::string(what) + ": expected a 1-D list of numbers, found shape " + shape_text(a));
    }
    require_finite(a, what);
    return std::vector<double>(a.data(), a.data() + a.size());
}

/// A stack of N items of shape `item` (e.g. {3} for points, {6} for joints, {4, 4} for matrices):
/// an array of shape (N, *item), or of shape item alone (one item, `single` true). Not checked for
/// finite values: the caller checks what it reads (fused into its loop, or require_finite).
struct Stack {
    py::array_t<double, py::array::c_style> array;
    py::ssize_t count = 0;
    bool single = false;
    [[nodiscard]] const double* item(py::ssize_t i, py::ssize_t item_size) const {
        return array.data() + i * item_size;
    }
};

/// The Stack of `obj`, refusing another shape with SizeMismatch ("points: expected shape (3,) or
/// (N, 3) (x, y, z in mm), found (4, 2)").
inline Stack stack_of(const py::handle& obj, std::initializer_list<py::ssize_t> item, const char* what,
                      const char* help) {
    Stack s;
    s.array = as_float_array(obj, what);
    const auto& a = s.array;
    const auto k = static_cast<py::ssize_t>(item.size());
    bool ok = a.ndim() == k || a.ndim() == k + 1;
    const py::ssize_t lead = a.ndim() == k + 1 ? 1 : 0;
    if (ok) {
        py::ssize_t i = 0;
        for (py::ssize_t d : item) ok = ok && a.shape(lead + i++) == d;
    }
    if (!ok) {
        std::string shape = "(";
        std::string stacked = "(N, ";
        py::ssize_t i = 0;
        for (py::ssize_t d : item) {
            shape += (i ? ", " : "") + std::to_string(d);
            stacked += (i ? ", " : "") + std::to_string(d);
            ++i;
        }
        shape += k == 1 ? ",)" : ")";
        stacked += ")";
        throw Error(ErrorCode::SizeMismatch, std::string(what) + ": expected shape " + shape + " or " + stacked + " (" +
                                                 help + "), found shape " + shape_text(a));
    }
    s.single = lead == 0;
    s.count = s.single ? 1 : a.shape(0);
    return s;
}

/// Refuses NaN and infinities in item i of a stack (NonFinite naming the row).
inline void require_finite_item(const Stack& s, py::ssize_t i, py::ssize_t item_size, const char* what) {
    const double* d = s.item(i, item_size);
    for (py::ssize_t j = 0; j < item_size; ++j) {
        if (!std::isfinite(d[j])) {
            throw Error(ErrorCode::NonFinite,
                        std::string(what) + ": " +
                            (s.single ? std::string("value ") : "row " + std::to_string(i) + ", value ") +
                            std::to_string(j) + " is " +
                            (std::isnan(d[j]) ? "NaN" : (d[j] > 0 ? "infinity" : "-infinity")) +
                            "; every value must be a finite number");
        }
    }
}

/// A new float64 array of the given shape.
inline py::array_t<double> new_array(std::vector<py::ssize_t> shape) { return py::array_t<double>(shape); }

/// numpy copies of Eigen values.
inline py::array_t<double> to_numpy(const Eigen::Matrix4d& M) {
    py::array_t<double> a({4, 4});
    double* d = a.mutable_data();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) d[4 * r + c] = M(r, c);
    return a;
}
inline py::array_t<double> to_numpy(const Eigen::Matrix3d& M) {
    py::array_t<double> a({3, 3});
    double* d = a.mutable_data();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) d[3 * r + c] = M(r, c);
    return a;
}
inline py::array_t<double> to_numpy(const Eigen::Vector3d& p) {
    py::array_t<double> a(3);
    double* d = a.mutable_data();
    for (int i = 0; i < 3; ++i) d[i] = p(i);
    return a;
}
template <std::size_t N>
py::array_t<double> to_numpy(const std::array<double, N>& v) {
    py::array_t<double> a(static_cast<py::ssize_t>(N));
    double* d = a.mutable_data();
    for (std::size_t i = 0; i < N; ++i) d[i] = v[i];
    return a;
}
inline py::array_t<double> to_numpy(const std::vector<double>& v) {
    py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
    double* d = a.mutable_data();
    for (std::size_t i = 0; i < v.size(); ++i) d[i] = v[i];
    return a;
}

}  // namespace cellframe::python

// ---- applications (src/python/bind_apps*.cpp): lists of points, joints and poses, numpy results ---

#include <cellframe/core/pose.hpp>

#include <algorithm>
#include <array>
#include <vector>

namespace cellframe::python {

/// An argument that takes any array-like value (a numpy array, a list, a tuple) and is checked by
/// the helpers below; it exists so that signatures and help() read "numpy.typing.ArrayLike"
/// instead of "handle".
class ArrayLike : public py::object {
public:
    PYBIND11_OBJECT_DEFAULT(ArrayLike, object, [](PyObject*) { return true; })
};

}  // namespace cellframe::python

namespace pybind11::detail {
template <>
struct handle_type_name<cellframe::python::ArrayLike> {
    static constexpr auto name = const_name("numpy.typing.ArrayLike");
};
}  // namespace pybind11::detail

namespace cellframe::python {

/// N rows of `cols` finite numbers from an array of shape (N, cols) or a list of sequences; an
/// empty list is N = 0. Refuses other shapes (SizeMismatch naming `what`, the shape found and
/// `meaning`, e.g. "x, y, z in mm"), non-numbers and non-finite values.
inline py::array_t<double, py::array::c_style> rows_of(const py::handle& obj, py::ssize_t cols, const char* what,
                                                       const char* meaning) {
    if ((py::isinstance<py::list>(obj) || py::isinstance<py::tuple>(obj)) && py::len(obj) == 0) {
        return py::array_t<double, py::array::c_style>(std::vector<py::ssize_t>{0, cols});
    }
    auto a = as_float_array(obj, what);
    if (a.ndim() != 2 || a.shape(1) != cols) {
        throw Error(ErrorCode::SizeMismatch, std::string(what) + ": expected an array of shape (N, " +
                                                 std::to_string(cols) + ") (" + meaning + " per row), found shape " +
                                                 shape_text(a));
    }
    require_finite(a, what);
    return a;
}

/// Points (mm) from an (N, 3) array or a list of 3-sequences.
inline std::vector<Eigen::Vector3d> points3(const py::handle& obj, const char* what) {
    auto a = rows_of(obj, 3, what, "x, y, z in mm");
    std::vector<Eigen::Vector3d> out(static_cast<std::size_t>(a.shape(0)));
    const double* d = a.data();
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = {d[3 * i], d[3 * i + 1], d[3 * i + 2]};
    return out;
}

/// 2D points from an (N, 2) array (`meaning` says what a row is).
inline std::vector<Eigen::Vector2d> points2(const py::handle& obj, const char* what, const char* meaning) {
    auto a = rows_of(obj, 2, what, meaning);
    std::vector<Eigen::Vector2d> out(static_cast<std::size_t>(a.shape(0)));
    const double* d = a.data();
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = {d[2 * i], d[2 * i + 1]};
    return out;
}

/// Joint sets (deg, J1..J6) from an (N, 6) array.
inline std::vector<std::array<double, 6>> joints6(const py::handle& obj, const char* what) {
    auto a = rows_of(obj, 6, what, "J1..J6 in degrees");
    std::vector<std::array<double, 6>> out(static_cast<std::size_t>(a.shape(0)));
    const double* d = a.data();
    for (std::size_t i = 0; i < out.size(); ++i)
        for (std::size_t j = 0; j < 6; ++j) out[i][j] = d[6 * i + j];
    return out;
}

/// One joint set (deg) from 6 values.
inline std::array<double, 6> joints_one(const py::handle& obj, const char* what) {
    auto a = as_float_array(obj, what);
    if (a.ndim() != 1 || a.shape(0) != 6) {
        throw Error(ErrorCode::SizeMismatch,
                    std::string(what) + ": expected 6 joint values (J1..J6 in degrees), found shape " + shape_text(a));
    }
    require_finite(a, what);
    std::array<double, 6> q{};
    for (std::size_t j = 0; j < 6; ++j) q[j] = a.data()[j];
    return q;
}

/// N finite values from a 1-D array or a list (`meaning` says what an entry is).
inline std::vector<double> values1(const py::handle& obj, const char* what, const char* meaning) {
    if ((py::isinstance<py::list>(obj) || py::isinstance<py::tuple>(obj)) && py::len(obj) == 0) return {};
    auto a = as_float_array(obj, what);
    if (a.ndim() != 1) {
        throw Error(ErrorCode::SizeMismatch, std::string(what) + ": expected a 1-D array (" + meaning +
                                                 " per entry), found shape " + shape_text(a));
    }
    require_finite(a, what);
    return {a.data(), a.data() + a.size()};
}

/// Target numbers (whole numbers ≥ 0), one per measurement; None gives `n` zeros.
inline std::vector<std::size_t> target_numbers(const py::handle& obj, std::size_t n, const char* what) {
    if (obj.is_none()) return std::vector<std::size_t>(n, 0);
    const std::vector<double> v = values1(obj, what, "a target number 0, 1, 2, ...");
    if (v.size() != n) {
        throw Error(ErrorCode::SizeMismatch, std::string(what) + ": " + std::to_string(v.size()) +
                                                 " target numbers for " + std::to_string(n) +
                                                 " measurements; give one per measurement (or none: all target 0)");
    }
    std::vector<std::size_t> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (v[i] < 0.0 || v[i] != std::floor(v[i]) || v[i] > 1e6) {
            throw Error(ErrorCode::InvalidArgument,
                        std::string(what) + "[" + std::to_string(i) + "] is " + std::to_string(v[i]) +
                            ": a target number is a whole number 0, 1, 2, ... (at most 1e6)");
        }
        out[i] = static_cast<std::size_t>(v[i]);
    }
    return out;
}

/// Poses from a list of cellframe.Pose, an (N, 6) array of FANUC x, y, z, w, p, r (mm, deg) or an
/// (N, 4, 4) array of rigid matrices (each checked: NotRigid otherwise).
inline std::vector<Pose> poses_from(const py::handle& obj, const char* what) {
    std::vector<Pose> out;
    if (py::isinstance<py::list>(obj) || py::isinstance<py::tuple>(obj)) {
        const auto seq = py::reinterpret_borrow<py::sequence>(obj);
        bool all_poses = py::len(seq) > 0;
        for (const auto item : seq) all_poses = all_poses && py::isinstance<Pose>(item);
        if (all_poses) {
            for (const auto item : seq) out.push_back(item.cast<Pose>());
            return out;
        }
        if (py::len(seq) == 0) return out;
    }
    auto a = as_float_array(obj, what);
    if (a.ndim() == 2 && a.shape(1) == 6) {
        require_finite(a, what);
        const double* d = a.data();
        for (py::ssize_t i = 0; i < a.shape(0); ++i) {
            const double* r = d + 6 * i;
            out.push_back(Pose::from_xyzwpr({r[0], r[1], r[2], r[3], r[4], r[5]}));
        }
        return out;
    }
    if (a.ndim() == 3 && a.shape(1) == 4 && a.shape(2) == 4) {
        require_finite(a, what);
        const double* d = a.data();
        for (py::ssize_t i = 0; i < a.shape(0); ++i) {
            Eigen::Matrix4d M;
            for (int r = 0; r < 4; ++r)
                for (int c = 0; c < 4; ++c) M(r, c) = d[16 * i + 4 * r + c];
            out.push_back(Pose::from_matrix(M));
        }
        return out;
    }
    throw Error(ErrorCode::SizeMismatch, std::string(what) +
                                             ": expected a list of cellframe.Pose, an (N, 6) array of x, y, z (mm), "
                                             "w, p, r (deg) or an (N, 4, 4) array of rigid matrices, found shape " +
                                             shape_text(a));
}

/// numpy copies of library values: (n,), (3,), (2,), (N,), (N, 3), (n, n), (6,).
inline py::array_t<double> np_vec(const double* v, py::ssize_t n) {
    py::array_t<double> a(n);
    std::copy(v, v + n, a.mutable_data());
    return a;
}
inline py::array_t<double> np_vec3(const Eigen::Vector3d& v) { return np_vec(v.data(), 3); }
inline py::array_t<double> np_vec2(const Eigen::Vector2d& v) { return np_vec(v.data(), 2); }
inline py::array_t<double> np_values(const std::vector<double>& v) {
    return np_vec(v.data(), static_cast<py::ssize_t>(v.size()));
}
inline py::array_t<double> np_rows3(const std::vector<Eigen::Vector3d>& v) {
    py::array_t<double> a(std::vector<py::ssize_t>{static_cast<py::ssize_t>(v.size()), 3});
    double* d = a.mutable_data();
    for (std::size_t i = 0; i < v.size(); ++i)
        for (Eigen::Index j = 0; j < 3; ++j) d[3 * i + static_cast<std::size_t>(j)] = v[i](j);
    return a;
}
template <int N>
inline py::array_t<double> np_matrix(const Eigen::Matrix<double, N, N>& M) {
    py::array_t<double> a(std::vector<py::ssize_t>{N, N});
    double* d = a.mutable_data();
    for (int r = 0; r < N; ++r)
        for (int c = 0; c < N; ++c) d[N * r + c] = M(r, c);
    return a;
}
inline py::array_t<double> np_square(std::size_t n, const std::vector<double>& row_major) {
    const auto s = static_cast<py::ssize_t>(n);
    py::array_t<double> a(std::vector<py::ssize_t>{s, s});
    std::copy(row_major.begin(), row_major.end(), a.mutable_data());
    return a;
}
inline py::array_t<double> np_joints(const std::array<double, 6>& q) { return np_vec(q.data(), 6); }

/// A 2-vector from 2 numbers, finite.
inline Eigen::Vector2d vector2(const py::handle& obj, const char* what) {
    auto a = as_float_array(obj, what);
    if (a.ndim() != 1 || a.shape(0) != 2) {
        throw Error(ErrorCode::SizeMismatch, std::string(what) + ": expected 2 values, found shape " + shape_text(a));
    }
    require_finite(a, what);
    return {a.data()[0], a.data()[1]};
}

/// An options struct from keyword arguments, `cellframe.TeachTolerances(min_rotation_deg=20)`:
/// each keyword sets the attribute of that name (T must be registered); an unknown name is
/// refused (InvalidArgument listing the fields).
template <typename T>
inline T options_from_kwargs(const py::kwargs& kw, const char* type_name) {
    T t{};
    py::object self = py::cast(&t, py::return_value_policy::reference);
    for (const auto& item : kw) {
        const std::string key = py::str(item.first);
        if (key.empty() || key[0] == '_' || !py::hasattr(self, key.c_str())) {
            std::string fields;
            for (const auto& name : py::module_::import("builtins").attr("dir")(self)) {
                const std::string n = py::str(name);
                if (!n.empty() && n[0] != '_') fields += (fields.empty() ? "" : ", ") + n;
            }
            throw Error(ErrorCode::InvalidArgument,
                        std::string(type_name) + " has no field '" + key + "'; the fields are: " + fields);
        }
        self.attr(key.c_str()) = item.second;
    }
    return t;
}

/// "TypeName(field=value, ...)" of an options struct (its public attributes, T registered).
template <typename T>
inline std::string options_repr(const T& t, const char* type_name) {
    py::object self = py::cast(&t, py::return_value_policy::reference);
    std::string out = std::string(type_name) + "(";
    bool first = true;
    for (const auto& name : py::module_::import("builtins").attr("dir")(self)) {
        const std::string n = py::str(name);
        if (n.empty() || n[0] == '_') continue;
        py::object v = self.attr(n.c_str());
        if (PyCallable_Check(v.ptr())) continue;
        out += (first ? "" : ", ") + n + "=" + std::string(py::repr(v));
        first = false;
    }
    return out + ")";
}

}  // namespace cellframe::python
