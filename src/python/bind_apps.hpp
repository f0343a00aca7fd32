#pragma once
// The parts of bind_apps (src/python/bind_apps*.cpp), called in this order by bind_apps(m) in
// src/python/bind_apps.cpp, the one entry of the application bindings.

#include <pybind11/pybind11.h>

#include <typeinfo>

namespace cellframe::python {

/// True when the C++ type T already has a Python class (registered by bind_core or an earlier part).
template <typename T>
[[nodiscard]] inline bool is_registered() {
    return pybind11::detail::get_type_info(typeid(T)) != nullptr;
}

/// Teaching: fit_frame, TCP and user frames (src/python/bind_apps_teach.cpp).
void bind_apps_teach(pybind11::module_& m);
/// Offsets, vision, cell transfer (src/python/bind_apps_cell.cpp).
void bind_apps_cell(pybind11::module_& m);
/// The simulated workcell (src/python/bind_apps_workcell.cpp).
void bind_apps_workcell(pybind11::module_& m);
/// Calibration, pose planning, compensation, calibrated frames, robot transfer
/// (src/python/bind_apps_calibration.cpp).
void bind_apps_calibration(pybind11::module_& m);
/// cellframe.report: the HTML reports (src/python/bind_apps_report.cpp).
void bind_apps_report(pybind11::module_& m);

}  // namespace cellframe::python
