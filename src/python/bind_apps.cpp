// Teaching, offsets, vision, cell transfer, workcell, calibration and compensation.

#include "bindings.hpp"

namespace py = pybind11;

namespace cellframe::python {

void bind_apps(py::module_& m) {
    (void)m;  // filled by the application bindings
}

}  // namespace cellframe::python
