#pragma once
// The Python module `cellframe` (pybind11): one registration function per part of the library,
// each in its own src/python/bind_<part>.cpp, called in this order by src/python/module.cpp.
// docs/python.md describes the module.

#include <pybind11/pybind11.h>

namespace cellframe {
class Pose;
struct Xyzwpr;
}  // namespace cellframe

namespace cellframe::python {

/// A Pose from a Python value: a cellframe.Pose, or a rigid 4×4 matrix (Pose::from_matrix; raises
/// cellframe.Error naming `what` for another shape, a non-finite or a non-rigid matrix).
Pose pose_of(const pybind11::handle& obj, const char* what);

/// The exception `cellframe.Error` (with `.code`, the ErrorCode's name) and the translation of
/// every cellframe::Error into it. Registered first.
void bind_error(pybind11::module_& m);

/// cellframe.Pose and cellframe.Xyzwpr (src/python/bind_pose.cpp). Registered second: every
/// other part uses them.
void bind_pose(pybind11::module_& m);

/// Pose, conventions, points, CONFIG, frame tables, robots and kinematics, motion checks, .LS
/// programs (src/python/bind_core*.cpp).
void bind_core(pybind11::module_& m);

/// Registered after bind_apps: the types of other layers the core's functions take (the
/// cell-transfer enums of fanuc.transfer), each only when bind_apps has not registered it.
void bind_core_late(pybind11::module_& m);

/// Teaching, offsets, vision, cell transfer, workcell, calibration and compensation
/// (src/python/bind_apps*.cpp).
void bind_apps(pybind11::module_& m);

}  // namespace cellframe::python
