// The Python module `cellframe`: `import cellframe` (docs/python.md).

#include <cellframe/version.hpp>

#include "bindings.hpp"

PYBIND11_MODULE(cellframe, m) {
    m.doc() = "cellframe: the frame math of industrial robot programming (FANUC conventions, mm and degrees)";
    m.attr("__version__") = CELLFRAME_VERSION_STRING;
    cellframe::python::bind_error(m);
    cellframe::python::bind_pose(m);
    cellframe::python::bind_core(m);
    cellframe::python::bind_apps(m);
    cellframe::python::bind_core_late(m);
}
