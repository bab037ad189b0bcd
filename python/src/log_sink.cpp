#include "log_sink.hpp"

#include <pybind11/pybind11.h>
#include <spdlog/details/null_mutex.h>
#include <spdlog/sinks/base_sink.h>
#include <spdlog/spdlog.h>

#include <memory>
#include <string>

namespace scoretrack::python {
namespace {

namespace py = pybind11;

int python_level(spdlog::level::level_enum level) {
  switch (level) {
    case spdlog::level::trace:
    case spdlog::level::debug:
      return 10;
    case spdlog::level::info:
      return 20;
    case spdlog::level::warn:
      return 30;
    case spdlog::level::err:
      return 40;
    default:
      return 50;
  }
}

// No mutex of its own: the GIL serialises the calls. (A sink mutex taken before the GIL could deadlock
// against a thread that holds the GIL and logs.) Library worker threads acquire the GIL here; entry
// points release it during long work, so they can.
class PythonLoggingSink final : public spdlog::sinks::base_sink<spdlog::details::null_mutex> {
 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    if (!Py_IsInitialized()) return;
    py::gil_scoped_acquire gil;
    // Nothing is cached across calls: Python objects must not outlive the interpreter in a static.
    PyObject* type = nullptr;
    PyObject* value = nullptr;
    PyObject* trace = nullptr;
    PyErr_Fetch(&type, &value, &trace);  // a pending exception (being raised) must survive the log call
    try {
      const std::string text(msg.payload.data(), msg.payload.size());
      py::module_::import("logging")
          .attr("getLogger")("scoretrack")
          .attr("log")(python_level(msg.level), text);
    } catch (py::error_already_set&) {
      // A failing handler must not turn into a C++ exception inside the library.
    }
    PyErr_Restore(type, value, trace);
  }
  void flush_() override {}
};

}  // namespace

void install_log_forwarding() {
  auto logger = std::make_shared<spdlog::logger>("scoretrack", std::make_shared<PythonLoggingSink>());
  logger->set_level(spdlog::level::info);
  spdlog::set_default_logger(logger);
}

void sync_log_level() {
  const int level =
      py::module_::import("logging").attr("getLogger")("scoretrack").attr("getEffectiveLevel")().cast<int>();
  const auto spd = level <= 10   ? spdlog::level::debug
                   : level <= 20 ? spdlog::level::info
                   : level <= 30 ? spdlog::level::warn
                   : level <= 40 ? spdlog::level::err
                                 : spdlog::level::critical;
  spdlog::set_level(spd);
}

}  // namespace scoretrack::python
