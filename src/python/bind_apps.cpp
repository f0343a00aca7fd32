// Teaching, offsets, vision, cell transfer, workcell, calibration and compensation: the one entry
// bind_apps(m), which calls the parts in src/python/bind_apps_*.cpp (bind_apps.hpp).

#include "bind_apps.hpp"

#include "bindings.hpp"

namespace py = pybind11;

namespace cellframe::python {

void bind_apps(py::module_& m) {
    bind_apps_teach(m);
    bind_apps_cell(m);
    bind_apps_workcell(m);
    bind_apps_calibration(m);
    bind_apps_report(m);
}

}  // namespace cellframe::python
