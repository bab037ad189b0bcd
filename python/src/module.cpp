// The _scoretrack extension module: a thin binding over the scoretrack library.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "errors.hpp"
#include "log_sink.hpp"

PYBIND11_MODULE(_scoretrack, m) {
  m.doc() = "scoretrack: nuScenes-style 3D multi-object tracking and its evaluation (C++ library binding)";
  scoretrack::python::register_errors(m);
  scoretrack::python::install_log_forwarding();
  scoretrack::python::bind_track(m);
  scoretrack::python::bind_eval(m);
  scoretrack::python::bind_sweep(m);
  scoretrack::python::bind_presets(m);
}
