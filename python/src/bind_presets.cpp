// presets() and build_info(): what `scoretrack presets` and `scoretrack --version` print.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "scoretrack/core/presets.hpp"
#include "scoretrack/core/version.hpp"

namespace py = pybind11;

namespace scoretrack::python {

void bind_presets(py::module_& m) {
  m.def(
      "presets",
      [] {
        py::dict out;
        for (const auto& p : builtin_presets()) {
          py::dict entry;
          entry["kind"] = std::string(preset_kind_name(p.kind));
          entry["description"] = preset_description(p);
          entry["json"] = std::string(p.text);
          out[py::str(std::string(p.name))] = entry;
        }
        return out;
      },
      "The built-in configs by name (every config= and --config takes them): {name: {kind, description, "
      "json}}");
  m.def(
      "build_info",
      [] {
        const BuildInfo b = build_info();
        py::dict out;
        out["version"] = std::string(b.version);
        out["commit"] = std::string(b.commit);
        out["build_type"] = std::string(b.build_type);
        out["dependencies"] = std::string(b.dependencies);
        return out;
      },
      "The version, git commit, build type and library versions of the compiled module");
}

}  // namespace scoretrack::python
