// scoretrack learn-update: fits the learned score update (CBMOT's network, or a monotone table) to
// training pairs (`track --write-training-pairs`, CBMOT's train_data_2input.json).
#include <spdlog/spdlog.h>

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/tracking/score_training.hpp"

namespace scoretrack::app {
namespace {

struct LearnArgs {
  std::string pairs, out, method = "network";
  int epochs = 1051, bins = 20, threads = 2;
  std::uint64_t seed = 0;
};

void run_learn_update(const LearnArgs& a) {
  // Every parameter and the output are checked before the pairs are read and the training runs.
  if (a.method != "network" && a.method != "isotonic")
    throw ConfigError("--method: expected network or isotonic, got \"" + excerpt(a.method) + "\"");
  if (a.method == "isotonic") tracking::check_isotonic_bins(a.bins);
  io::check_output_file(a.out, "--out");
  const auto t0 = std::chrono::steady_clock::now();
  const auto pairs = tracking::read_training_pairs(a.pairs);
  std::size_t positive = 0;
  for (const auto& p : pairs) positive += p.positive ? 1 : 0;
  spdlog::info("{}: {} pairs, {} positive", a.pairs, pairs.size(), positive);
  std::optional<tracking::ScoreModel> model;
  if (a.method == "network") {
    tracking::NetworkTrainingOptions o;
    o.epochs = a.epochs;
    o.seed = a.seed;
    o.threads = a.threads;
    o.progress = [&](int epoch, double loss) {
      if (epoch % 100 == 0 || epoch + 1 == a.epochs) spdlog::info("epoch {}: loss {:.6f}", epoch, loss);
    };
    model.emplace(tracking::fit_network(pairs, o));
  } else {
    model.emplace(tracking::fit_isotonic_table(pairs, a.bins));
  }
  const auto fit = tracking::evaluate_pairs(*model, pairs);
  io::write_file_atomically(a.out, model->to_json().dump() + "\n");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  spdlog::info("wrote {} ({}): on the pairs SmoothL1 {:.5f}, accuracy {:.4f} ({:.1f} s)", a.out, a.method,
               fit.loss, fit.accuracy, seconds);
}

}  // namespace

void add_learn_update_command(CLI::App& app) {
  auto args = std::make_shared<LearnArgs>();
  auto* cmd = app.add_subcommand("learn-update",
                                 "Fit the learned score update (--score-update learned) to training pairs");
  cmd->add_option("--pairs", args->pairs,
                  "Training pairs (track --write-training-pairs; CBMOT's train_data_2input.json)")
      ->required();
  cmd->add_option("--out", args->out, "The score model to write (JSON, for --score-model)")->required();
  cmd->add_option("--method", args->method,
                  "network: CBMOT's 2-4x100-1 network and training; isotonic: a monotone 2-D table")
      ->capture_default_str();
  cmd->add_option("--epochs", args->epochs, "Training epochs (full batches) of the network")
      ->check(integer_in<int>(1))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of the initialisation, batches and dropout")
      ->check(integer_in<std::uint64_t>(0))
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "Threads (1 to 4; the result does not depend on it)")
      ->check(integer_in<int>(1, 4))
      ->capture_default_str();
  cmd->add_option("--bins", args->bins, "Cells per axis of the isotonic table")
      ->check(integer_in<int>(1, 1000))
      ->capture_default_str();
  cmd->callback([args, cmd] {
    // Each method has its own options: one given to the other method would be ignored.
    if (args->method == "network") refuse_given(cmd, {"--bins"}, "with --method network");
    if (args->method == "isotonic")
      refuse_given(cmd, {"--epochs", "--seed", "--threads"}, "with --method isotonic");
    run_learn_update(*args);
  });
}

}  // namespace scoretrack::app
