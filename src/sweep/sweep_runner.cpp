#include "scoretrack/sweep/sweep_runner.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_map>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/interrupt.hpp"
#include "scoretrack/core/threads.hpp"

namespace scoretrack::sweep {

SweepPlan plan_sweep(const ParameterGrid& grid, const Shard& shard, std::vector<SweepRow> existing,
                     bool need_extra) {
  std::unordered_map<std::string, std::size_t> by_key;
  for (std::size_t i = 0; i < existing.size(); ++i) by_key.emplace(config_key(existing[i].config), i);
  std::vector<bool> used(existing.size(), false);
  SweepPlan plan;
  for (std::uint64_t i = shard.index; i < grid.size(); i += shard.count) {
    tracking::TrackerConfig c;
    try {
      c = grid.config(i);
    } catch (const ConfigError& e) {
      std::string params;
      for (const auto& [name, value] : grid.parameters(i)) params += " " + name + "=" + value;
      throw ConfigError(concat("configuration ", std::to_string(i), " (",
                               params.substr(params.empty() ? 0 : 1), "): ", e.what()));
    }
    const auto found = by_key.find(config_key(tracking::to_json(c)));
    if (found == by_key.end() || used[found->second]) {
      plan.todo.push_back(i);
      continue;
    }
    used[found->second] = true;
    SweepRow row = existing[found->second];
    row.index = i;
    row.params = grid.parameters(i);
    if (need_extra && !row.extra) {
      plan.todo.push_back(i);  // run again for its extra metrics; the new row replaces this one
      plan.stale.push_back(std::move(row));
      continue;
    }
    plan.done.push_back(std::move(row));
  }
  for (std::size_t i = 0; i < existing.size(); ++i) {
    if (!used[i]) plan.foreign.push_back(std::move(existing[i]));
  }
  return plan;
}

SweepRunResult run_configurations(const SweepData& data, const ParameterGrid& grid,
                                  const std::vector<std::uint64_t>& indices, const SweepRunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  SweepRunResult out;
  const std::size_t total = indices.size();
  unsigned jobs = options.jobs ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  jobs = static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(jobs, total)));

  std::vector<std::optional<SweepRow>> slots(total);
  std::mutex mutex;
  std::condition_variable changed;
  std::size_t finished = 0;
  std::exception_ptr error;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  double track_seconds = 0, eval_seconds = 0, track_cpu = 0, eval_cpu = 0;

  auto worker = [&] {
    for (std::size_t k; !stop && (k = next.fetch_add(1)) < total;) {
      try {
        throw_if_interrupted();
        const auto config = grid.config(indices[k]);
        const ConfigEvaluation ev = evaluate_config(data, config, 1);
        SweepRow row = make_row(indices[k], grid.parameters(indices[k]), tracking::to_json(config), ev.result,
                                ev.extra ? &*ev.extra : nullptr);
        const std::lock_guard lock(mutex);
        slots[k] = std::move(row);
        track_seconds += ev.track_seconds;
        eval_seconds += ev.eval_seconds;
        track_cpu += ev.track_cpu_seconds;
        eval_cpu += ev.eval_cpu_seconds;
        ++finished;
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
      changed.notify_all();
    }
  };

  auto finished_rows = [&] {
    std::vector<SweepRow> rows;
    for (const auto& s : slots)
      if (s) rows.push_back(*s);
    return rows;
  };

  ThreadGroup pool("the sweep's jobs", [&] {
    stop = true;
    changed.notify_all();
  });
  for (unsigned t = 0; t < jobs && total > 0; ++t) pool.start(worker);
  auto last_checkpoint = std::chrono::steady_clock::now();
  std::size_t reported = static_cast<std::size_t>(-1);
  {
    std::unique_lock lock(mutex);
    while (finished < total && !stop) {
      changed.wait_for(lock, std::chrono::milliseconds(500));
      if (finished != reported) {
        reported = finished;
        if (options.progress) options.progress(finished, total);
      }
      const auto now = std::chrono::steady_clock::now();
      if (options.checkpoint &&
          std::chrono::duration<double>(now - last_checkpoint).count() >= options.checkpoint_seconds) {
        last_checkpoint = now;
        auto rows = finished_rows();
        lock.unlock();
        options.checkpoint(rows);
        lock.lock();
      }
    }
  }
  pool.join();
  if (options.progress && reported != finished) options.progress(finished, total);
  if (error) {
    if (options.checkpoint) options.checkpoint(finished_rows());
    std::rethrow_exception(error);
  }
  out.rows.reserve(total);
  for (auto& s : slots) out.rows.push_back(std::move(*s));
  out.track_seconds = track_seconds;
  out.eval_seconds = eval_seconds;
  out.track_cpu_seconds = track_cpu;
  out.eval_cpu_seconds = eval_cpu;
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace scoretrack::sweep
