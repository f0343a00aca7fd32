#include "bind_apps.hpp"
namespace cellframe::python { void bind_apps_cell(pybind11::module_&) {} }
