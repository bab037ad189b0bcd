#pragma once
// Running a sweep: which configurations of the grid still need a run (shard, resume), and the parallel
// loop that evaluates them, one configuration per job at a time.
#include <cstdint>
#include <functional>
#include <vector>

#include "scoretrack/sweep/config_evaluation.hpp"
#include "scoretrack/sweep/parameter_grid.hpp"
#include "scoretrack/sweep/sweep_row.hpp"

namespace scoretrack::sweep {

struct SweepPlan {
  std::vector<std::uint64_t> todo;  // grid indices to run, ascending
  std::vector<SweepRow> done;       // rows of this shard already in the results (re-indexed to this grid)
  std::vector<SweepRow> foreign;  // earlier rows that are not configurations of this shard: kept as they are
  // Rows without extra metrics of configurations in `todo` (need_extra; re-indexed): not results of this
  // run, but kept in the files until their new rows replace them.
  std::vector<SweepRow> stale;
};

// Every configuration of `shard` whose effective config is not among `existing` goes to `todo`; with
// `need_extra` also those whose row has no extra metrics (the old row goes to `stale`).
// Validates every configuration's config (so bad combinations fail before any work).
SweepPlan plan_sweep(const ParameterGrid& grid, const Shard& shard, std::vector<SweepRow> existing,
                     bool need_extra = false);

struct SweepRunOptions {
  unsigned jobs = 0;  // 0 = hardware threads
  std::function<void(std::size_t done, std::size_t total)> progress;
  // Called from the calling thread with the rows finished so far, every checkpoint_seconds.
  std::function<void(const std::vector<SweepRow>& finished)> checkpoint;
  double checkpoint_seconds = 10.0;
};

struct SweepRunResult {
  std::vector<SweepRow> rows;  // in the order of `indices`
  // Summed over configurations: wall clock of the jobs, and their threads' CPU time.
  double track_seconds = 0.0;
  double eval_seconds = 0.0;
  double track_cpu_seconds = 0.0;
  double eval_cpu_seconds = 0.0;
  double wall_seconds = 0.0;
};

// Evaluates grid configurations `indices` on `jobs` threads, each with a single-threaded evaluation.
// Rows depend only on the configurations, never on the job count or the finishing order. If a
// configuration throws, the remaining ones are abandoned, `checkpoint` gets the finished rows, and the
// error is rethrown.
SweepRunResult run_configurations(const SweepData& data, const ParameterGrid& grid,
                                  const std::vector<std::uint64_t>& indices, const SweepRunOptions& options);

}  // namespace scoretrack::sweep
