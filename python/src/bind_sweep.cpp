// scoretrack.sweep and scoretrack.simulate.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <utility>

#include "bindings.hpp"
#include "convert.hpp"
#include "log_sink.hpp"
#include "progress_log.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/persist/ois_simulation.hpp"
#include "scoretrack/sim/simulate.hpp"
#include "scoretrack/sweep/parameter_grid.hpp"
#include "scoretrack/sweep/sweep_inputs.hpp"
#include "scoretrack/sweep/sweep_runner.hpp"

namespace scoretrack::python {
namespace {

std::string path_arg(py::handle value, const char* name) {
  const auto p = as_path(value);
  if (!p) throw ConfigError(std::string(name) + " must be a path");
  return *p;
}

py::list sweep(py::handle detections, py::handle dataroot, py::handle grid, const std::string& version,
               const std::string& split, py::handle config, unsigned jobs, std::uint64_t max_configs,
               py::handle eval_config_path, bool ignore_extra_samples, bool extra_metrics) {
  sync_log_level();
  const tracking::TrackerConfig base = tracker_config(config);
  if (!PyDict_Check(grid.ptr()))
    throw ConfigError("grid must be a dict {name: \"start:stop:step\" | [values]}");
  auto axes = sweep::axes_from_json(to_json(grid, "grid"), "grid");
  const auto parameter_grid = sweep::make_grid(base, std::move(axes), max_configs);
  sweep::SweepInputRequest request;
  request.detections = path_arg(detections, "detections");
  request.dataroot = path_arg(dataroot, "dataroot");
  request.version = version;
  request.split = split;
  if (!eval_config_path.is_none()) request.eval_config = path_arg(eval_config_path, "eval_config");
  std::vector<sweep::SweepRow> rows;
  {
    py::gil_scoped_release release;
    const auto plan = sweep::plan_sweep(parameter_grid, sweep::Shard{}, {});
    const auto inputs = sweep::load_sweep_inputs(request);
    sweep::check_sweep_inputs(inputs, request, ignore_extra_samples);
    ProgressLog progress("sweep configurations");
    sweep::SweepRunOptions options;
    options.jobs = jobs;
    options.progress = [&](std::size_t done, std::size_t total) { progress.update(done, total); };
    auto data = inputs.data();
    data.extra_metrics = extra_metrics;
    rows = sweep::run_configurations(data, parameter_grid, plan.todo, options).rows;
  }
  py::list out;
  for (const auto& row : rows) out.append(json_loads(sweep::to_jsonl_line(row)));
  return out;
}

// Each argument is None when not given: ois=True refuses the ones it would ignore, as `simulate --ois` does.
py::dict simulate(py::handle out_dir, std::optional<long long> scenes, long long seed,
                  std::optional<std::string> version, std::optional<std::string> split,
                  std::optional<long long> boxes_per_sample, std::optional<std::string> difficulty,
                  std::optional<long long> samples_per_scene, bool ois,
                  std::optional<double> centroid_noise_scale, std::optional<double> odometry_drift) {
  sync_log_level();
  if (seed < 0) throw ConfigError("seed must not be negative");
  const std::string out = path_arg(out_dir, "out_dir");
  py::dict summary;
  if (ois) {
    const std::pair<const char*, bool> ignored[] = {
        {"scenes", scenes.has_value()},         {"version", version.has_value()},
        {"split", split.has_value()},           {"boxes_per_sample", boxes_per_sample.has_value()},
        {"difficulty", difficulty.has_value()}, {"samples_per_scene", samples_per_scene.has_value()}};
    for (const auto& [name, given] : ignored)
      if (given)
        throw ConfigError(concat("simulate: ", name,
                                 " has no effect with ois=True (its arguments are seed, centroid_noise_scale "
                                 "and odometry_drift)"));
    persist::OisSimulationOptions ois_options;
    if (centroid_noise_scale) ois_options.centroid_noise_scale = *centroid_noise_scale;
    if (odometry_drift) ois_options.odometry_drift = *odometry_drift;
    persist::validate(ois_options);
    io::check_output_directory(out, "out_dir");
    {
      py::gil_scoped_release release;
      std::filesystem::create_directories(out);
      persist::simulate_ois(out, static_cast<std::uint64_t>(seed), ois_options);
    }
    summary["out_dir"] = out;
    return summary;
  }
  if (centroid_noise_scale || odometry_drift)
    throw ConfigError("simulate: centroid_noise_scale and odometry_drift need ois=True");
  sim::SimulateOptions options;
  const long long n = scenes.value_or(10), per_scene = samples_per_scene.value_or(40),
                  boxes = boxes_per_sample.value_or(500);
  if (n <= 0) throw ConfigError("scenes must be positive");
  if (per_scene <= 0) throw ConfigError("samples_per_scene must be positive");
  if (boxes < 0) throw ConfigError("boxes_per_sample must not be negative");
  const std::string level = difficulty.value_or("nuscenes");
  const auto d = sim::parse_difficulty(level);
  if (!d) throw ConfigError("difficulty must be easy, nuscenes or hard, got " + in_quotes(level));
  options.out_dir = out;
  options.scenes = static_cast<std::size_t>(n);
  options.seed = static_cast<std::uint64_t>(seed);
  options.version = version.value_or("v1.0-trainval");
  options.split = split.value_or("val");
  options.boxes_per_sample = static_cast<std::size_t>(boxes);
  options.difficulty = *d;
  options.samples_per_scene = static_cast<std::size_t>(per_scene);
  io::check_output_directory(options.out_dir, "out_dir");
  sim::SimulateSummary s;
  {
    py::gil_scoped_release release;
    s = sim::simulate(options);
  }
  summary["out_dir"] = options.out_dir.string();
  summary["scenes"] = s.scenes;
  summary["samples"] = s.samples;
  summary["instances"] = s.instances;
  summary["annotations"] = s.annotations;
  summary["detections"] = s.detections;
  summary["bytes_written"] = s.bytes_written;
  return summary;
}

}  // namespace

void bind_sweep(py::module_& m) {
  m.def("sweep", &sweep, py::arg("detections"), py::arg("dataroot"), py::arg("grid"), py::kw_only(),
        py::arg("version") = "v1.0-trainval", py::arg("split") = "val", py::arg("config") = py::none(),
        py::arg("jobs") = 0u, py::arg("max_configs") = 10000u, py::arg("eval_config") = py::none(),
        py::arg("ignore_extra_samples") = false, py::arg("extra_metrics") = false,
        R"doc(Track and evaluate every configuration of a grid, as `scoretrack sweep` does (in memory).

detections: a detection file path; dataroot/version/split: the ground truth.
grid: {parameter: "start:stop:step" | "a,b,c" | [values]}, the grid file's format (any `--set` name;
    activation, deletion, detection stand for the *_threshold parameters).
config: the base tracker config (the forms of scoretrack.track). jobs: configurations in parallel
    (0 = hardware threads). max_configs: larger grids are refused. eval_config: an evaluation config file.
extra_metrics: also compute HOTA and IDF1 (as `sweep --extra-metrics`, or `--metric hota`), in each
    row's "extra_metrics".

Returns one dict per configuration in grid order, as the lines of results.jsonl: index, params,
metrics (the 17 mean metrics, None where undefined), amota and mota per class, with extra_metrics=True
also extra_metrics ({"label_metrics": {"hota": {class: v}, "idf1": {class: v}}, "hota": v, ..., "idfn": v}),
config. Rank them with e.g. max(rows, key=lambda r: r["extra_metrics"]["hota"]).)doc");

  m.def("simulate", &simulate, py::arg("out_dir"), py::kw_only(), py::arg("scenes") = py::none(),
        py::arg("seed") = 0, py::arg("version") = py::none(), py::arg("split") = py::none(),
        py::arg("boxes_per_sample") = py::none(), py::arg("difficulty") = py::none(),
        py::arg("samples_per_scene") = py::none(), py::arg("ois") = false,
        py::arg("centroid_noise_scale") = py::none(), py::arg("odometry_drift") = py::none(),
        R"doc(Write a synthetic nuScenes database, detections and frames_meta.json, as `scoretrack simulate`.

Same parameters and output as the command (byte-identical for a seed); an argument left None takes the
command's default (scenes 10, version "v1.0-trainval", split "val", boxes_per_sample 500, difficulty
"nuscenes", samples_per_scene 40). Returns a summary dict (scenes, samples, instances, annotations,
detections, bytes_written).

ois=True writes the Object Integrity Score experiment instead (`simulate --ois`): it takes seed,
centroid_noise_scale (default 1) and odometry_drift (default 0.002 m); any of the other arguments given
with it is refused (ConfigError), as are the two OIS arguments without it. Returns {"out_dir"}.)doc");
}

}  // namespace scoretrack::python
