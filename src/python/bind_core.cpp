// Pose, conventions, points, CONFIG, frame tables, robots and kinematics, motion checks, .LS.

#include <cellframe/core/pose.hpp>

#include "bindings.hpp"

namespace py = pybind11;

namespace cellframe::python {

void bind_core(py::module_& m) {
    (void)m;  // filled by the core bindings
}

}  // namespace cellframe::python
