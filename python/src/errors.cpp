#include "errors.hpp"

#include "scoretrack/core/error.hpp"

namespace scoretrack::python {

namespace py = pybind11;

void register_errors(py::module_& m) {
  // Leaked on purpose: the type lives as long as the interpreter, and a static py::object would be
  // destroyed after it.
  static PyObject* input_error = PyErr_NewExceptionWithDoc(
      "scoretrack.InputError",
      "Bad input data. str(e) is the one-line message naming the file and the place; "
      "e.file and e.place hold them apart (place may be empty).",
      PyExc_Exception, nullptr);
  m.add_object("InputError", py::handle(input_error));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object exc = py::reinterpret_borrow<py::object>(input_error)(e.what());
      exc.attr("file") = e.file();
      exc.attr("place") = e.place();
      PyErr_SetObject(input_error, exc.ptr());
    } catch (const ConfigError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const Error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
}

}  // namespace scoretrack::python
