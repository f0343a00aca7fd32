// cellframe.Error: every cellframe::Error raised in Python, with its code.

#include <cellframe/core/error.hpp>

#include <string>

#include "bindings.hpp"

namespace py = pybind11;

namespace cellframe::python {

void bind_error(py::module_& m) {
    // A Python class deriving from Exception: `except cellframe.Error as e: e.code` ("ParseError").
    static py::exception<Error> error(m, "Error");
    error.doc() =
        "A cellframe error: the message states the value found, the limit and what to do; .code is the "
        "ErrorCode's name (e.g. 'ParseError', 'Unreachable').";
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const Error& e) {
            py::object cls = py::reinterpret_borrow<py::object>(error.ptr());
            py::object instance = cls(std::string(e.what()));
            instance.attr("code") = std::string(to_string(e.code()));
            PyErr_SetObject(error.ptr(), instance.ptr());
        }
    });
}

}  // namespace cellframe::python
