#pragma once
// Library errors as Python exceptions: ConfigError -> ValueError, InputError -> scoretrack.InputError
// (with `file` and `place` attributes), other library errors -> RuntimeError.
#include <pybind11/pybind11.h>

namespace scoretrack::python {

void register_errors(pybind11::module_& m);

}  // namespace scoretrack::python
