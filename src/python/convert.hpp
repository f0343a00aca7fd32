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
