#include "bind_apps.hpp"
namespace cellframe::python { void bind_apps_calibration(pybind11::module_&) {} }
