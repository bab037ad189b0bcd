// `scoretrack persist`: the Object Integrity Score object map (Choi et al. 2019) and its label-consistency
// evaluation against ground truth.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <memory>
#include <sstream>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/io/run_paths.hpp"
#include "scoretrack/persist/label_consistency.hpp"
#include "scoretrack/persist/map_output.hpp"
#include "scoretrack/persist/ois_config.hpp"
#include "scoretrack/persist/ois_input.hpp"

namespace scoretrack::app {
namespace {

struct PersistOptions {
  std::string input;
  std::string output;
  std::string config;
  std::string log;
  std::string eval;
  std::string eval_json;
  std::string bins;
  bool dump_config = false;
};

std::vector<double> parse_bins(const std::string& text) {
  std::vector<double> edges;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      edges.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw ConfigError("--bins: '" + excerpt(item) + "' is not a number");
    }
  }
  return edges;
}

void run_persist(const PersistOptions& o) {
  persist::OisConfig config;
  if (!o.config.empty()) config = persist::load_ois_config_or_preset(o.config);
  if (o.dump_config) {
    // Printing the config is all --dump-config does: the run's inputs and outputs would be ignored.
    for (const auto& [value, flag] : {std::pair{&o.input, "--input"},
                                      {&o.output, "--output"},
                                      {&o.log, "--log"},
                                      {&o.eval, "--eval"},
                                      {&o.eval_json, "--eval-json"},
                                      {&o.bins, "--bins"}})
      if (!value->empty())
        throw ConfigError(
            concat("persist --dump-config prints the config and exits: ", flag, " has no effect with it"));
    std::printf("%s\n", persist::ois_config_json(config).c_str());
    return;
  }
  if (o.input.empty()) throw ConfigError("persist: --input FRAMES.json is required");
  if (o.output.empty() && o.eval.empty())
    throw ConfigError("persist: give --output MAP.json and/or --eval GT.json");
  if (!o.eval_json.empty() && o.eval.empty()) throw ConfigError("persist: --eval-json needs --eval");
  if (!o.log.empty() && o.output.empty()) throw ConfigError("persist: --log needs --output");

  persist::ConsistencyOptions eval_options;
  if (!o.bins.empty()) {
    if (o.eval.empty()) throw ConfigError("persist: --bins needs --eval");
    eval_options.bin_edges = parse_bins(o.bins);
  }
  persist::validate(eval_options);
  // Every output path is checked before any work; none may replace another or an input.
  io::check_run_paths("persist", {{"--input", o.input, io::PathRole::input},
                                  {"--eval", o.eval, io::PathRole::input},
                                  {"--config", o.config, io::PathRole::config},
                                  {"--output", o.output, io::PathRole::output},
                                  {"--log", o.log, io::PathRole::output},
                                  {"--eval-json", o.eval_json, io::PathRole::output}});

  const auto sequences = persist::read_ois_input(o.input);
  std::size_t frames = 0, detections = 0;
  for (const auto& s : sequences) {
    frames += s.frames.size();
    for (const auto& f : s.frames) detections += f.detections.size();
  }
  spdlog::info("{}: {} sequence(s), {} frames, {} detections", o.input, sequences.size(), frames, detections);

  // Ground truth is read before anything is written, so bad truth leaves no output behind.
  std::vector<persist::GroundTruthSequence> truth;
  if (!o.eval.empty()) truth = persist::read_ois_ground_truth(o.eval);

  // Every document is built before the first is written: a failure leaves none of them.
  std::string map_json, log_json, report_table, report_json;
  std::size_t objects = 0;
  if (!o.output.empty()) {
    const auto results = persist::build_object_maps(sequences, config);
    for (const auto& r : results) objects += r.objects.size();
    map_json = persist::object_map_json(results, config);
    if (!o.log.empty()) log_json = persist::association_log_json(results);
  }
  if (!o.eval.empty()) {
    const auto report = persist::evaluate_label_consistency(sequences, truth, config, eval_options, o.eval);
    report_table = persist::format_consistency_table(report);
    if (!o.eval_json.empty()) report_json = persist::consistency_report_json(report);
  }
  std::vector<io::AtomicFile> files;
  const auto prepare = [&](const std::string& path, const std::string& bytes) {
    if (path.empty()) return;
    files.emplace_back(path);
    files.back().write(bytes);
  };
  prepare(o.output, map_json);
  prepare(o.log, log_json);
  prepare(o.eval_json, report_json);
  for (auto& f : files) f.commit();
  if (!o.output.empty()) spdlog::info("wrote {} objects to {}", objects, o.output);
  if (!o.eval.empty()) {
    std::printf(
        "label consistency (share of in-view object-frames in which the map holds the true label)\n%s",
        report_table.c_str());
  }
}

}  // namespace

void add_persist_command(CLI::App& app) {
  auto options = std::make_shared<PersistOptions>();
  auto* cmd = app.add_subcommand(
      "persist", "Persistent object labels with the Object Integrity Score (Choi et al. 2019)");
  cmd->add_option("--input", options->input, "Frames JSON (docs/persist.md)")->check(CLI::ExistingFile);
  cmd->add_option("--output", options->output, "Object map JSON to write");
  cmd->add_option("--config", options->config,
                  "OIS config JSON (configs/ois.json) or a preset name: ois (the paper's rule), ois-clean");
  cmd->add_option("--log", options->log, "Per-frame association log JSON to write (with --output)");
  cmd->add_option("--eval", options->eval, "Ground truth JSON: print the label-consistency report")
      ->check(CLI::ExistingFile);
  cmd->add_option("--eval-json", options->eval_json, "Also write the label-consistency report as JSON");
  cmd->add_option("--bins", options->bins,
                  "Distance bin edges in metres, comma separated (default 0.3,0.6,1,1.5,2,2.5,3.0001)");
  cmd->add_flag("--dump-config", options->dump_config, "Print the effective config and exit");
  cmd->callback([options] { run_persist(*options); });
}

}  // namespace scoretrack::app
