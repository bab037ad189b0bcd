// `scoretrack sweep`: many tracker configurations over detections and ground truth loaded once, and
// `scoretrack sweep merge` for the shards of a cluster run.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "cache_flags.hpp"
#include "cli_checks.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/eval/eval_config.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/io/directory_lock.hpp"
#include "scoretrack/sweep/input_fingerprint.hpp"
#include "scoretrack/sweep/memory_budget.hpp"
#include "scoretrack/sweep/per_class_selection.hpp"
#include "scoretrack/sweep/results_files.hpp"
#include "scoretrack/sweep/sweep_inputs.hpp"
#include "scoretrack/sweep/sweep_runner.hpp"
#include "scoretrack/tracking/fusion_config.hpp"

namespace scoretrack::app {
namespace {

struct SweepArgs {
  std::string fuse;
  std::string detections, dataroot, version = "v1.0-trainval", split = "val", config, grid_file,
                                    metric = "amota", shard = "0/1", out, eval_config, mem;
  std::vector<std::string> grids;
  unsigned jobs = 0;
  std::uint64_t max_configs = 10000;
  double checkpoint_every = 10.0;
  bool per_class = false, ignore_extra = false, extra_metrics = false;
  GtCacheFlags cache;
};

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out, metric = "amota";
};

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

sweep::RankMetric metric_or_throw(const std::string& name) {
  const auto m = sweep::RankMetric::parse(name);
  if (!m)
    throw ConfigError("--metric: unknown metric '" + excerpt(name) + "' (" + sweep::rank_metric_names() +
                      ")");
  return *m;
}

// Rows ranked by an extra metric that lack it (their sweep ran without the extra metrics) rank last.
void warn_rows_without_extra(const std::vector<sweep::SweepRow>& rows, const sweep::RankMetric& metric,
                             const std::string& where) {
  if (!metric.is_extra()) return;
  const auto missing = std::count_if(rows.begin(), rows.end(), [](const auto& r) { return !r.extra; });
  if (missing > 0) {
    spdlog::warn("{}: {} of {} rows have no {} (computed without --extra-metrics): ranked last", where,
                 missing, rows.size(), metric.name());
  }
}

void write_best(const std::filesystem::path& dir, const tracking::TrackerConfig& config) {
  io::write_file_atomically(dir / sweep::kBestConfig, tracking::to_json(config).dump(2) + "\n");
}

// The ranked table on stdout and best.json from the best row.
std::size_t report_best(const std::vector<sweep::SweepRow>& rows, const sweep::RankMetric& metric,
                        const std::filesystem::path& out, const tracking::TrackerConfig& base) {
  const auto order = sweep::rank_rows(rows, metric);
  std::cout << sweep::ranked_table(rows, metric, 10) << std::flush;
  write_best(out, sweep::row_config(rows[order.front()], base));
  return order.front();
}

// Prints what the sweep will need and returns the job count to run with; refuses a --jobs that does not
// fit in `--mem` or in the memory this machine (or its cgroup) has left.
unsigned checked_jobs(const SweepArgs& a, const eval::GroundTruth& gt, std::size_t configurations) {
  std::uint64_t gt_boxes = 0;
  for (const auto& scene : gt.scenes)
    for (const auto& s : scene.samples) gt_boxes += s.boxes.size();
  const auto estimate =
      sweep::estimate_sweep_memory(std::filesystem::file_size(a.detections), gt.num_samples(), gt_boxes);
  const bool explicit_jobs = a.jobs != 0;
  unsigned jobs = explicit_jobs ? a.jobs : std::max(1u, std::thread::hardware_concurrency());
  jobs = static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(jobs, configurations)));
  std::string source = "--mem";
  std::optional<std::uint64_t> limit;
  if (!a.mem.empty())
    limit = sweep::parse_memory_size(a.mem);
  else
    limit = sweep::available_memory_bytes(&source);
  spdlog::info(
      "sweep: memory needed: {} shared (detections, ground truth) + {} per job = {} for {} jobs{}",
      sweep::format_bytes(estimate.shared_bytes), sweep::format_bytes(estimate.per_job_bytes),
      sweep::format_bytes(estimate.total(jobs)), jobs,
      limit ? concat("; ", sweep::format_bytes(*limit), " available (", source, ")") : std::string());
  if (!limit || estimate.total(jobs) <= *limit) return jobs;
  const unsigned fit = std::min(estimate.max_jobs(*limit), jobs);
  if (fit == 0 || explicit_jobs) {
    throw ConfigError(concat("sweep: --jobs ", std::to_string(jobs), " needs about ",
                             sweep::format_bytes(estimate.total(jobs)), " but only ",
                             sweep::format_bytes(*limit), " are available (", source, "); ",
                             fit == 0 ? std::string("not even one job fits: use a machine or --mem with more")
                                      : concat("at most --jobs ", std::to_string(fit), " fits")));
  }
  spdlog::warn("sweep: {} jobs would not fit in {}; running {}", jobs, sweep::format_bytes(*limit), fit);
  return fit;
}

void run_sweep(const SweepArgs& a) {
  // Everything that can be wrong with the request is checked before data is loaded.
  const auto metric = metric_or_throw(a.metric);
  if (a.per_class) sweep::check_per_class_metric(metric);
  // HOTA and IDF1 cost a pass of their own: only when a ranking or the flag asks for them.
  const bool extra_metrics = a.extra_metrics || metric.is_extra();
  if (a.out.empty()) throw ConfigError("sweep needs --out DIR");
  io::check_output_directory(a.out, "--out");
  tracking::TrackerConfig base;
  if (!a.config.empty()) base = tracking::load_config(a.config);  // a preset name or a file
  // As `track --fuse`: camera tracklets with a config without a fusion stage fuse with main.py's defaults.
  if (!a.fuse.empty() && !base.fusion) base.fusion = tracking::FusionConfig{};
  std::vector<sweep::GridAxis> axes;
  if (!a.grid_file.empty()) axes = sweep::load_grid_file(a.grid_file);
  for (const auto& g : a.grids) axes.push_back(sweep::parse_axis(g));
  const bool fusion_axis = std::any_of(axes.begin(), axes.end(), [](const sweep::GridAxis& x) {
    return x.name == "fusion" || x.name.starts_with("fusion.");
  });
  const auto grid = sweep::make_grid(base, std::move(axes), a.max_configs);
  if ((base.fusion || fusion_axis) && a.fuse.empty()) {
    throw ConfigError(
        "sweep: the configs have a \"fusion\" stage: give the camera tracklets with --fuse CAMERA.json");
  }
  if (a.per_class && (base.fusion || fusion_axis))
    throw ConfigError("sweep --per-class does not support configs with a fusion stage");
  const auto shard = sweep::parse_shard(a.shard);
  if (a.per_class && shard.count > 1) {
    throw ConfigError("--per-class needs the whole grid; run the shards without it");
  }
  if (a.detections.empty() || a.dataroot.empty())
    throw ConfigError("sweep needs --detections and --dataroot");
  if (!a.mem.empty()) sweep::parse_memory_size(a.mem);  // a malformed --mem fails before any work
  if (!std::filesystem::is_regular_file(a.detections))
    throw InputError(a.detections, "", "detection file does not exist");
  if (!a.fuse.empty() && !std::filesystem::is_regular_file(a.fuse))
    throw InputError(a.fuse, "", "camera tracklet file (--fuse) does not exist");
  const std::filesystem::path out = a.out;
  const sweep::SweepInputRequest request{.detections = a.detections,
                                         .dataroot = a.dataroot,
                                         .version = a.version,
                                         .split = a.split,
                                         .eval_config = a.eval_config,
                                         .camera = a.fuse,
                                         .gt_cache = a.cache.options(),
                                         .on_ground_truth = nullptr};
  const auto fingerprint = sweep::input_fingerprint(request);
  // One sweep at a time per folder: a second one would interleave its rows with ours.
  const io::DirectoryLock lock(out, "--out");
  // Rows are matched by tracker config only: those of other inputs must not pass for done.
  auto recorded = sweep::read_input_fingerprint(out);
  auto previous = sweep::read_results(out);
  sweep::check_resume_inputs(out, recorded, fingerprint, !previous.empty());
  auto plan = sweep::plan_sweep(grid, shard, std::move(previous), extra_metrics);
  const std::size_t shard_size = plan.todo.size() + plan.done.size();
  if (!plan.foreign.empty()) {
    spdlog::warn(
        "sweep: {} rows in {} are not configurations of this grid/shard: kept in the results files "
        "with their own indices, not ranked (use a new --out to keep grids apart)",
        plan.foreign.size(), a.out);
  }
  spdlog::info("sweep: {} configurations in the grid, {} in shard {}/{}, {} already done, {} to run",
               grid.size(), shard_size, shard.index, shard.count, plan.done.size(), plan.todo.size());
  if (!plan.stale.empty())
    spdlog::info("sweep: {} of them have rows without extra metrics and run again", plan.stale.size());

  // Data are loaded only when something needs them (a finished sweep re-run just rewrites the outputs).
  std::optional<sweep::SweepInputs> inputs;
  sweep::SweepData data;
  unsigned jobs = a.jobs;
  if (!plan.todo.empty() || a.per_class) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto on_ground_truth = [&](const eval::GroundTruth& gt) {
      jobs = checked_jobs(a, gt, std::max<std::size_t>(1, plan.todo.size()));
    };
    auto load = request;
    load.on_ground_truth = on_ground_truth;
    inputs = sweep::load_sweep_inputs(load);
    data = inputs->data();
    data.extra_metrics = extra_metrics;
    const auto& ds = inputs->detections.stats();
    spdlog::info(
        "sweep: ground truth of {} scenes ({} samples) and {} detections loaded in {:.1f} s ({:.0f} MB of "
        "boxes)",
        inputs->gt.scenes.size(), inputs->gt.num_samples(), ds.boxes, since(t0),
        inputs->detections.memory_bytes() / 1e6);
    sweep::check_sweep_inputs(*inputs, load, a.ignore_extra);
  }

  auto all_rows = [&](const std::vector<sweep::SweepRow>& finished) {
    std::vector<sweep::SweepRow> rows = plan.done;
    rows.insert(rows.end(), finished.begin(), finished.end());
    return rows;
  };
  // Rows of other grids, and old rows not replaced yet (merge_rows keeps the first of a config: `rows`'s).
  auto with_foreign = [&](std::vector<sweep::SweepRow> rows) {
    rows.insert(rows.end(), plan.foreign.begin(), plan.foreign.end());
    rows.insert(rows.end(), plan.stale.begin(), plan.stale.end());
    return sweep::merge_rows(std::move(rows));
  };

  Progress bar("sweep");
  const bool terminal = ::isatty(STDERR_FILENO);
  const auto run_start = std::chrono::steady_clock::now();
  auto last_log = run_start;
  sweep::SweepRunOptions options;
  options.jobs = jobs;
  options.progress = [&](std::size_t done, std::size_t total) {
    if (terminal) return bar.update(done, total);
    const auto now = std::chrono::steady_clock::now();
    if (done != total && std::chrono::duration<double>(now - last_log).count() < 5.0) return;
    last_log = now;
    const double elapsed = since(run_start);
    const double eta = done ? elapsed * static_cast<double>(total - done) / static_cast<double>(done) : 0.0;
    spdlog::info("sweep: {}/{} configurations, {:.1f} s, ETA {:.1f} s", done, total, elapsed, eta);
  };
  options.checkpoint_seconds = a.checkpoint_every;
  // The fingerprint goes in with the first rows (results never without it; a failed first run leaves
  // nothing).
  const auto save = [&](const std::vector<sweep::SweepRow>& rows) {
    if (!recorded) {
      sweep::write_input_fingerprint(out, fingerprint);
      recorded = fingerprint;
    }
    sweep::write_results(out, rows);
  };
  options.checkpoint = [&](const std::vector<sweep::SweepRow>& finished) {
    save(with_foreign(all_rows(finished)));
  };
  const auto run = sweep::run_configurations(data, grid, plan.todo, options);
  const auto rows = sweep::merge_rows(all_rows(run.rows));
  save(with_foreign(rows));
  if (!run.rows.empty()) {
    const double n = static_cast<double>(run.rows.size());
    spdlog::info(
        "sweep: {} configurations in {:.1f} s wall, {:.2f} s per configuration; per configuration and job: "
        "tracking {:.2f} s wall / {:.2f} s CPU, evaluation {:.2f} s wall / {:.2f} s CPU",
        run.rows.size(), run.wall_seconds, run.wall_seconds / n, run.track_seconds / n,
        run.track_cpu_seconds / n, run.eval_seconds / n, run.eval_cpu_seconds / n);
  }
  if (rows.empty()) return;
  // Best and table over this grid's rows (rows of other grids stay in the files only).
  const std::size_t best = report_best(rows, metric, out, base);
  spdlog::info("sweep: best by {} is configuration {} ({}); wrote {}/{{{}, {}, {}}}", a.metric,
               rows[best].index, sweep::format_number(metric.value(rows[best])), a.out, sweep::kResultsCsv,
               sweep::kResultsJsonl, sweep::kBestConfig);
  if (a.per_class) {
    const auto t2 = std::chrono::steady_clock::now();
    const auto outcome = sweep::evaluate_per_class(data, rows, best, metric, base, 0);
    const auto report = sweep::per_class_report(rows, best, metric, outcome);
    io::write_file_atomically(out / "best_per_class.json", report.dump(2) + "\n");
    write_best(out, outcome.per_class_config);
    std::cout << "\nper-class selection by " << a.metric << ":\n";
    for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
      const auto& r = rows[outcome.class_rows[c]];
      std::string params;
      for (const auto& [n, v] : r.params) params += " " + n + "=" + v;
      std::cout << "  " << kClassNames[c] << ": configuration " << r.index << " "
                << sweep::format_number(sweep::class_metric(r, metric, static_cast<ObjectClass>(c))) << " |"
                << params << "\n";
    }
    std::cout << "  best single row:                      " << a.metric << " "
              << sweep::format_number(metric.value(rows[best])) << "\n"
              << "  per-class config (evaluated, best.json): " << a.metric << " "
              << sweep::format_number(metric.value(outcome.per_class_tracking, outcome.per_class_extra
                                                                                   ? &*outcome.per_class_extra
                                                                                   : nullptr))
              << "\n"
              << "  one shared tracker, per-class max_distance (evaluated): " << a.metric << " "
              << sweep::format_number(
                     metric.value(outcome.single_config_result,
                                  outcome.single_config_extra ? &*outcome.single_config_extra : nullptr))
              << "\n"
              << std::flush;
    spdlog::info("sweep: per-class combinations evaluated in {:.1f} s; wrote {}/best_per_class.json",
                 since(t2), a.out);
  }
}

void run_merge(const MergeArgs& a) {
  const auto metric = metric_or_throw(a.metric);
  if (a.dirs.empty()) throw ConfigError("sweep merge needs at least one DIR");
  if (a.out.empty()) throw ConfigError("sweep merge needs --out DIR");
  io::check_output_directory(a.out, "--out");
  for (const auto& d : a.dirs) {
    if (!std::filesystem::exists(std::filesystem::path(d) / sweep::kResultsJsonl)) {
      throw ConfigError(d + ": no " + sweep::kResultsJsonl + " (not a sweep directory)");
    }
  }
  // No sweep may write a folder while it is read or written here: --out is locked as a sweep locks it,
  // every other input folder shared (a sweep still running in one is refused, none starts meanwhile).
  const io::DirectoryLock lock(a.out, "sweep merge --out");
  std::vector<std::unique_ptr<io::DirectoryReadLock>> read_locks;
  for (const auto& d : a.dirs) {
    std::error_code ec;
    if (!std::filesystem::equivalent(d, a.out, ec))
      read_locks.push_back(std::make_unique<io::DirectoryReadLock>(d, "sweep merge"));
  }
  // Rows are identified by config only: folders of other inputs would drop each other's rows as duplicates.
  const auto fingerprint = sweep::check_merge_inputs(a.dirs);
  std::vector<sweep::SweepRow> rows;
  for (const auto& d : a.dirs) {
    auto part = sweep::read_results(d);
    spdlog::info("sweep merge: {} rows from {}", part.size(), d);
    rows.insert(rows.end(), std::make_move_iterator(part.begin()), std::make_move_iterator(part.end()));
  }
  const std::size_t read = rows.size();
  rows = sweep::merge_rows(std::move(rows));
  sweep::write_input_fingerprint(a.out, fingerprint);
  sweep::write_results(a.out, rows);
  spdlog::info("sweep merge: {} rows ({} duplicates dropped) -> {}", rows.size(), read - rows.size(), a.out);
  warn_rows_without_extra(rows, metric, "sweep merge");
  if (!rows.empty()) report_best(rows, metric, a.out, tracking::TrackerConfig{});
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  auto merge = std::make_shared<MergeArgs>();
  auto* cmd =
      app.add_subcommand("sweep", "Track and evaluate a grid of tracker configurations in one process");
  cmd->add_option("--detections", args->detections, "Detection submission JSON (loaded once)");
  cmd->add_option("--fuse", args->fuse, "Camera tracklets for configs with a fusion stage (loaded once)");
  cmd->add_option("--dataroot", args->dataroot, "nuScenes root with the tables of the ground truth");
  cmd->add_option("--version", args->version, "Database version folder")->capture_default_str();
  cmd->add_option("--split", args->split, "Evaluation split (official or splits.json)")
      ->capture_default_str();
  cmd->add_option("--config", args->config, "Base tracker config JSON or preset name");
  cmd->add_option(
      "--grid", args->grids,
      "NAME=START:STOP:STEP (inclusive) or NAME=A,B,C (repeatable; activation, deletion and detection "
      "stand for the *_threshold parameters)");
  cmd->add_option("--grid-file", args->grid_file,
                  "Grid JSON {name: \"a:b:s\" | [values]} (before --grid axes)");
  cmd->add_option("--jobs", args->jobs,
                  "Configurations evaluated in parallel (0 = hardware threads; at most 256)")
      ->check(thread_count());
  cmd->add_option("--mem", args->mem,
                  "Memory limit of this process, e.g. a cluster node's (6G, 6000M; plain numbers are MB as "
                  "in Slurm); default: what the machine and its cgroup have available");
  cmd->add_option("--metric", args->metric,
                  "Ranking metric: a devkit metric (amota, mota, ids, ...) or an extra metric (hota, idf1, "
                  "deta, assa, ...: computed for every configuration)")
      ->capture_default_str();
  cmd->add_flag(
      "--extra-metrics", args->extra_metrics,
      "Also compute eval --extra-metrics' HOTA and IDF1 for every configuration (implied by an extra "
      "--metric); their columns are added to the results");
  cmd->add_flag("--per-class", args->per_class, "Choose parameters per class and evaluate their combination");
  cmd->add_flag("--ignore-extra-samples", args->ignore_extra,
                "Skip detections of samples outside the split instead of refusing the file");
  cmd->add_option("--shard", args->shard, "I/N: run configurations I, I+N, I+2N, ...")->capture_default_str();
  cmd->add_option("--max-configs", args->max_configs, "Refuse larger grids")
      ->check(integer_in<std::uint64_t>(1))
      ->capture_default_str();
  cmd->add_option("--checkpoint-every", args->checkpoint_every,
                  "Seconds between saves of the finished rows to --out (what an interrupted sweep keeps)")
      ->check(number_in(0.01, 86400))
      ->capture_default_str();
  args->cache.add_to(cmd, "Ground-truth cache folder (as eval --cache-dir)");
  cmd->add_option("--eval-config", args->eval_config, "Evaluation config JSON (default tracking_nips_2019)");
  cmd->add_option("--out", args->out,
                  "Sweep directory (results.csv, results.jsonl, best.json; resumed if present)");

  auto* merge_cmd = cmd->add_subcommand("merge", "Merge sweep directories (e.g. shards) into one");
  merge_cmd->add_option("dirs", merge->dirs, "Sweep directories")->required();
  merge_cmd->add_option("--out", merge->out, "Merged sweep directory")->required();
  merge_cmd->add_option("--metric", merge->metric, "Ranking metric (as sweep --metric)")
      ->capture_default_str();
  merge_cmd->callback([merge, cmd] {
    // Options of `sweep` itself (before `merge`, or after it by CLI11's fallthrough) do nothing here.
    for (const CLI::Option* opt : cmd->get_options()) {
      if (opt->count() > 0 && opt != cmd->get_help_ptr()) {
        throw ConfigError(concat("sweep merge: ", opt->get_name(),
                                 " was given to sweep, not to merge, and would do nothing (merge takes DIRS, "
                                 "--out and --metric, after the word merge)"));
      }
    }
    run_merge(*merge);
  });
  cmd->callback([args, merge_cmd] {
    if (merge_cmd->parsed()) return;
    run_sweep(*args);
  });
}

}  // namespace scoretrack::app
