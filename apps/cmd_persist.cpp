// `scoretrack persist`: the Object Integrity Score object map (Choi et al. 2019) and its label-consistency
// evaluation against ground truth.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/io/atomic_file.hpp"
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
    std::printf("%s\n", persist::ois_config_json(config).c_str());
    return;
  }
  if (o.input.empty()) throw ConfigError("persist: --input FRAMES.json is required");
  if (o.output.empty() && o.eval.empty())
    throw ConfigError("persist: give --output MAP.json and/or --eval GT.json");
  if (!o.eval_json.empty() && o.eval.empty()) throw ConfigError("persist: --eval-json needs --eval");
  if (!o.log.empty() && o.output.empty()) throw ConfigError("persist: --log needs --output");

  persist::ConsistencyOptions eval_options;
  if (!o.bins.empty()) eval_options.bin_edges = parse_bins(o.bins);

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

  if (!o.output.empty()) {
    const auto results = persist::build_object_maps(sequences, config);
    std::size_t objects = 0;
    for (const auto& r : results) objects += r.objects.size();
    // Both documents are built first so that an error cannot leave one written without the other.
    const std::string map_json = persist::object_map_json(results, config);
    const std::string log_json = o.log.empty() ? std::string() : persist::association_log_json(results);
    io::write_file_atomically(o.output, map_json);
    if (!o.log.empty()) io::write_file_atomically(o.log, log_json);
    spdlog::info("wrote {} objects to {}", objects, o.output);
  }
  if (!o.eval.empty()) {
    const auto report = persist::evaluate_label_consistency(sequences, truth, config, eval_options, o.eval);
    std::printf(
        "label consistency (share of in-view object-frames in which the map holds the true label)\n%s",
        persist::format_consistency_table(report).c_str());
    if (!o.eval_json.empty())
      io::write_file_atomically(o.eval_json, persist::consistency_report_json(report));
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
