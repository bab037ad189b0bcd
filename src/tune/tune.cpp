#include "scoretrack/tune/tune.hpp"

#include <spdlog/spdlog.h>

#include <fmt/format.h>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/interrupt.hpp"
#include "scoretrack/core/threads.hpp"
#include "scoretrack/eval/hota.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/io/json_parse.hpp"
#include "scoretrack/sweep/input_fingerprint.hpp"
#include "scoretrack/tune/search_method.hpp"
#include "scoretrack/tune/stats_prior.hpp"

namespace scoretrack::tune {
namespace {

using Clock = std::chrono::steady_clock;

std::string errno_text() {
  return std::strerror(errno);
}

std::string metric_name(TuneMetric m) {
  return m == TuneMetric::amota ? "amota" : "hota";
}

Score score_of(const sweep::ConfigEvaluation& e, TuneMetric metric) {
  Score s;
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    s.classes[c] = metric == TuneMetric::amota
                       ? e.result.label(eval::Metric::amota, static_cast<ObjectClass>(c))
                   : e.extra->classes[c].evaluated ? eval::alpha_mean(e.extra->classes[c].hota.hota)
                                                   : std::nan("");
  }
  s.overall = metric == TuneMetric::amota ? e.result.overall(eval::Metric::amota)
                                          : eval::alpha_mean(e.extra->hota_mean.hota);
  return s;
}

nlohmann::json score_json(const Score& s) {
  nlohmann::json classes = nlohmann::json::object();
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c)
    classes[std::string(kClassNames[c])] =
        std::isfinite(s.classes[c]) ? nlohmann::json(s.classes[c]) : nlohmann::json(nullptr);
  return {{"overall", s.overall}, {"classes", classes}};
}

Score score_from_json(const nlohmann::json& j) {
  Score s;
  s.overall = j.at("overall").get<double>();
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    const auto& v = j.at("classes").at(std::string(kClassNames[c]));
    s.classes[c] = v.is_null() ? std::nan("") : v.get<double>();
  }
  return s;
}

// What the state file belongs to: a state written for other inputs or settings is not reused. The inputs
// are fingerprinted as a sweep folder's are (the detections' content hash included).
std::string fingerprint(const TuneOptions& o) {
  return fmt::format("{}|{}|{}|{}", sweep::input_fingerprint(o.inputs).dump(), o.base, metric_name(o.metric),
                     o.search);
}

// The evaluations of this tune and of the runs it resumes, keyed by the config's JSON text. Read when
// constructed (before any data is loaded, so that a bad state file fails first), written from open().
class EvaluationLog {
 public:
  EvaluationLog(const std::filesystem::path& path, const std::string& fingerprint)
      : path_(path), fingerprint_(fingerprint) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string(), "", concat("cannot read the tune's state file: ", errno_text()));
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    bool foreign = false;
    std::size_t n = 0;
    for (std::size_t start = 0; start < text.size() && !foreign;) {
      const auto end = text.find('\n', start);
      const std::string line = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
      start = end == std::string::npos ? text.size() : end + 1;
      ++n;
      // Only the last line, without its newline, can be cut off by an interruption; any other bad line is
      // damage, and resuming from the lines before it would silently redo (or skip) the rest.
      const bool cut_off = end == std::string::npos;
      const auto bad = [&](const std::string& why) {
        throw InputError(path.string(), "line " + std::to_string(n),
                         why + " (delete the state file to start the tune afresh)");
      };
      nlohmann::json j;
      try {
        j = io::parse_json(line, path.string() + ": line " + std::to_string(n), io::JsonKind::input);
      } catch (const nlohmann::json::exception&) {
        if (cut_off) break;
        bad("not a state record: malformed JSON");
      } catch (const InputError& e) {  // a key given twice, a number beyond double
        if (cut_off) break;
        const std::string what = e.what(), prefix = path.string() + ": line " + std::to_string(n) + ": ";
        bad("not a state record: " + (what.starts_with(prefix) ? what.substr(prefix.size()) : what));
      }
      if (n == 1) {
        if (!j.is_object() || !j.contains("fingerprint"))
          bad("the first line is not the state's fingerprint");
        foreign = j["fingerprint"] != fingerprint;
        continue;
      }
      try {
        const auto score = score_from_json(j.at("score"));
        const auto seconds = j.at("seconds").get<double>();
        cache_[j.at("config").get<std::string>()] = score;
        seconds_ += seconds;
      } catch (const nlohmann::json::exception&) {
        if (cut_off) break;
        bad("not a state record: expected \"config\", \"score\" and \"seconds\"");
      }
    }
    if (foreign) {
      cache_.clear();
      seconds_ = 0.0;
      spdlog::warn("tune: {} belongs to other inputs or settings; starting afresh", path.string());
    } else if (!cache_.empty()) {
      spdlog::info("tune: resuming from {}: {} evaluations, {:.1f} min of search done", path.string(),
                   cache_.size(), seconds_ / 60.0);
    }
    resumed_ = cache_.size();
  }
  // Rewrites the file with what was kept, then appends to it.
  void open() {
    out_.open(path_, std::ios::trunc);
    if (!out_) throw Error(concat(path_.string(), ": cannot write the tune's state file: ", errno_text()));
    out_ << nlohmann::json{{"fingerprint", fingerprint_}}.dump() << "\n";
    for (const auto& [config, score] : cache_)
      out_ << nlohmann::json{{"config", config}, {"score", score_json(score)}, {"seconds", 0.0}}.dump()
           << "\n";
    out_.flush();
  }
  const Score* find(const std::string& key) const {
    const auto it = cache_.find(key);
    return it == cache_.end() ? nullptr : &it->second;
  }
  void add(const std::string& key, const Score& s, double seconds) {
    std::lock_guard lock(mutex_);
    cache_[key] = s;
    out_ << nlohmann::json{{"config", key}, {"score", score_json(s)}, {"seconds", seconds}}.dump() << "\n";
    out_.flush();
  }
  double previous_seconds() const { return seconds_; }
  std::size_t resumed() const { return resumed_; }
  void remove() {
    out_.close();
    std::filesystem::remove(path_);
  }

 private:
  std::filesystem::path path_;
  std::string fingerprint_;
  std::map<std::string, Score> cache_;
  double seconds_ = 0.0;
  std::size_t resumed_ = 0;
  std::ofstream out_;
  std::mutex mutex_;
};

}  // namespace

std::filesystem::path state_file(const std::filesystem::path& out) {
  return std::filesystem::path(out.string() + ".tune-state.jsonl");
}

tracking::TrackerConfig load_tune_base(const std::string& name) {
  tracking::TrackerConfig base = tracking::load_config(name);
  if (base.tracker != tracking::TrackerKind::kalman || !base.per_class.empty() || base.fusion) {
    throw ConfigError("tune: --base " + name +
                      " must be a Kalman tracker config without per_class entries or a fusion stage "
                      "(e.g. the preset scoretrack)");
  }
  return base;
}

TuneOutcome run_tune(const TuneOptions& o) {
  if (!(o.minutes > 0)) throw ConfigError("tune: --minutes must be positive");
  const SearchMethod search = search_method(o.search, o.max_rounds);
  tracking::TrackerConfig base = o.base_config ? *o.base_config : load_tune_base(o.base);
  // The state file is checked (a folder, a damaged line) before anything is loaded.
  io::check_output_file(state_file(o.out), "--out's state file");
  EvaluationLog log(state_file(o.out), fingerprint(o));
  // The budget counts from here: loading and measuring are part of the minutes the user gave.
  const auto start = Clock::now();
  spdlog::info("tune: loading the ground truth and the detections");
  sweep::SweepInputs inputs = sweep::load_sweep_inputs(o.inputs);
  sweep::check_sweep_inputs(inputs, o.inputs, o.ignore_extra_samples);
  sweep::SweepData data = inputs.data();
  data.extra_metrics = o.metric == TuneMetric::hota;

  TuneOutcome out;
  spdlog::info("tune: stage 1/3, measuring the detector on {} samples", inputs.gt.num_samples());
  out.stats = measure_detector(inputs.detections, inputs.gt);

  log.open();
  const double budget = o.minutes * 60.0;
  double last_batch_seconds = 0.0;  // a batch is started only if one like the last still fits the budget
  bool scoring_start = false;       // the base and the prior are scored whatever the budget
  const auto elapsed = [&] {
    return log.previous_seconds() + std::chrono::duration<double>(Clock::now() - start).count();
  };
  const unsigned threads = std::max(1u, o.threads);
  // Runs configs `threads` at a time; a config already evaluated (this run or a resumed one) is read back.
  const BatchEvaluator evaluate = [&](const std::vector<tracking::TrackerConfig>& configs) {
    std::vector<std::optional<Score>> scores(configs.size());
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < configs.size(); ++i) {
      if (const Score* s = log.find(tracking::to_json(configs[i]).dump())) {
        scores[i] = *s;
      } else {
        todo.push_back(i);
      }
    }
    if (todo.empty()) return scores;
    // The uncached ones stay nullopt: the budget is spent.
    if (!scoring_start && elapsed() + last_batch_seconds >= budget) return scores;
    std::vector<std::exception_ptr> errors(configs.size());
    const unsigned eval_threads =
        std::max(1u, threads / static_cast<unsigned>(std::min<std::size_t>(todo.size(), threads)));
    for (std::size_t first = 0; first < todo.size(); first += threads) {
      const auto t0 = Clock::now();
      ThreadGroup workers("the tune's evaluations");  // each ends with its evaluation
      for (std::size_t k = first; k < std::min(todo.size(), first + threads); ++k) {
        workers.start([&, i = todo[k]] {
          try {
            scores[i] = score_of(sweep::evaluate_config(data, configs[i], eval_threads), o.metric);
          } catch (...) {
            errors[i] = std::current_exception();
          }
        });
      }
      workers.join();
      for (const auto& e : errors) {
        if (e) std::rethrow_exception(e);
      }
      const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
      last_batch_seconds = seconds;
      const std::size_t n = std::min(todo.size(), first + threads) - first;
      for (std::size_t k = first; k < first + n; ++k)
        log.add(tracking::to_json(configs[todo[k]]).dump(), *scores[todo[k]], seconds / n);
    }
    return scores;
  };
  const auto must = [&](const tracking::TrackerConfig& c) {
    scoring_start = true;
    auto s = evaluate({c}).front();
    scoring_start = false;
    return *s;
  };

  spdlog::info("tune: stage 2/3, the base and the measured prior");
  out.before = must(base);
  const tracking::TrackerConfig prior = prior_from_stats(base, out.stats);
  out.prior = must(prior);
  const bool from_prior = out.prior.overall >= out.before.overall;
  spdlog::info(
      "tune: {} {:.4f} for --base {}, {:.4f} with the measured noise and gates; searching from the {}",
      metric_name(o.metric), out.before.overall, o.base, out.prior.overall, from_prior ? "prior" : "base");

  spdlog::info("tune: stage 3/3, searching for {:.1f} min", std::max(0.0, budget - elapsed()) / 60.0);
  const SearchResult found = search(
      from_prior ? prior : base, from_prior ? out.prior : out.before, kalman_search_keys(base), evaluate,
      [&](const SearchProgress& p) {
        // The coordinate search reports per key of a round; the NLopt methods have neither.
        const std::string where = p.key.empty() ? o.search : fmt::format("round {}, {}", p.round + 1, p.key);
        spdlog::info("tune: {}: {} configs tried, best {} {:.4f}, {:.1f} min left", where, p.evaluations + 2,
                     metric_name(o.metric), p.best_overall, std::max(0.0, budget - elapsed()) / 60.0);
      });
  out.config = found.config;
  out.after = found.score;
  out.evaluations = found.evaluations + 2;
  out.evaluations_resumed = log.resumed();
  out.rounds = found.rounds;
  out.budget_spent = found.budget_spent;
  out.search_seconds = elapsed();

  // A failing report leaves OUT as it was and the state file for a resume.
  if (o.before_output) o.before_output(out);
  throw_if_interrupted();  // a signal during the report: OUT is not written either
  io::write_file_atomically(o.out, tuned_config_json(out, o).dump(2) + "\n");
  log.remove();
  return out;
}

nlohmann::ordered_json tuned_config_json(const TuneOutcome& r, const TuneOptions& o) {
  nlohmann::ordered_json j;
  j["description"] = fmt::format(
      "scoretrack tune of {} on {} ({} samples): {} {:.4f} before, {:.4f} after (tuning data; check on other "
      "scenes)",
      o.base, o.inputs.detections.string(), r.stats.samples, metric_name(o.metric), r.before.overall,
      r.after.overall);
  nlohmann::ordered_json rec;
  rec["detections"] = o.inputs.detections.string();
  rec["dataroot"] = o.inputs.dataroot.string();
  rec["version"] = o.inputs.version;
  rec["split"] = o.inputs.split;
  if (!o.inputs.scenes.empty()) rec["scenes"] = o.inputs.scenes;
  rec["base"] = o.base;
  rec["metric"] = metric_name(o.metric);
  rec["search"] = o.search;
  rec["minutes"] = o.minutes;
  rec["search_minutes"] = r.search_seconds / 60.0;
  rec["evaluations"] = r.evaluations;
  rec["rounds"] = r.rounds;
  rec["budget_spent"] = r.budget_spent;
  rec["before"] = score_json(r.before);
  rec["prior"] = score_json(r.prior);
  rec["after"] = score_json(r.after);
  j["tuned"] = rec;
  const nlohmann::json config = tracking::to_json(r.config);  // (items() does not keep a temporary alive)
  for (const auto& [k, v] : config.items()) j[k] = v;
  return j;
}

}  // namespace scoretrack::tune
