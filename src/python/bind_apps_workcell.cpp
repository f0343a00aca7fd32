#include "bind_apps.hpp"
namespace cellframe::python { void bind_apps_workcell(pybind11::module_&) {} }
