#pragma once
// The parts of the core bindings (bind_core*.cpp), called by bind_core / bind_core_late
// (src/python/bind_core.cpp). Internal to src/python.

#include <cellframe/kinematics/robot.hpp>

#include <pybind11/pybind11.h>

#include "convert.hpp"

namespace cellframe::python {

/// Robots, presets, fk / ik, singularities, DH chains, joint ↔ Cartesian, motion checks
/// (src/python/bind_core_kinematics.cpp).
void bind_core_kinematics(pybind11::module_& m);

/// The submodule cellframe.fanuc: .LS programs read, inspected, edited and written
/// (src/python/bind_core_ls.cpp).
void bind_core_ls(pybind11::module_& m);

/// The cell-transfer types fanuc.transfer takes (TransferMode, ToolTransfer, RobotTool), each
/// registered only when the application bindings have not registered it.
void bind_core_ls_late(pybind11::module_& m);

/// Six joint values (deg) from a sequence or array of shape (6,), finite.
inline Joints joints_of(const pybind11::handle& obj, const char* what) {
    return vector_n<6>(obj, what, "J1..J6 in degrees");
}

}  // namespace cellframe::python
