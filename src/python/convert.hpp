#pragma once
// Conversions between numpy / Python values and the library's types, shared by every
// src/python/bind_*.cpp. Every check raises cellframe.Error (a cellframe::Error) naming the
// argument, the shape or value found and what is expected: no NaN reaches the library, no wrong
// shape is guessed.

#include <cellframe/core/error.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <string>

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

}  // namespace cellframe::python
