#pragma once
// The parts of the _scoretrack module, one per area.
#include <pybind11/pybind11.h>

namespace scoretrack::python {

void bind_track(pybind11::module_& m);
void bind_eval(pybind11::module_& m);
void bind_sweep(pybind11::module_& m);
void bind_presets(pybind11::module_& m);

}  // namespace scoretrack::python
