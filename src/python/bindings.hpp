#pragma once
// The Python module `cellframe` (pybind11): one registration function per part of the library,
// each in its own src/python/bind_<part>.cpp, called in this order by src/python/module.cpp.
// docs/python.md describes the module.

#include <pybind11/pybind11.h>

namespace cellframe::python {

/// The exception `cellframe.Error` (with `.code`, the ErrorCode's name) and the translation of
/// every cellframe::Error into it. Registered first.
void bind_error(pybind11::module_& m);

/// cellframe.Pose and cellframe.Xyzwpr (src/python/bind_pose.cpp). Registered second: every
/// other part uses them.
void bind_pose(pybind11::module_& m);

/// Pose, conventions, points, CONFIG, frame tables, robots and kinematics, motion checks, .LS
/// programs (src/python/bind_core*.cpp).
void bind_core(pybind11::module_& m);

/// Teaching, offsets, vision, cell transfer, workcell, calibration and compensation
/// (src/python/bind_apps*.cpp).
void bind_apps(pybind11::module_& m);

}  // namespace cellframe::python
