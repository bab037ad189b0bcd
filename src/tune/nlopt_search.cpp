#include "scoretrack/tune/nlopt_search.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <nlopt.hpp>

#include "scoretrack/core/error.hpp"

namespace scoretrack::tune {
namespace {

// One searched number: a key, for one class (per-class keys) or shared.
struct Coordinate {
  std::string parameter;  // "kalman.r_pos.car" or "decay"
  const SearchKey* key;
};

std::vector<Coordinate> coordinates(const tracking::TrackerConfig& start,
                                    const std::vector<SearchKey>& keys) {
  std::vector<Coordinate> out;
  for (const SearchKey& k : keys) {
    if (!k.per_class) {
      out.push_back({k.name, &k});
      continue;
    }
    for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
      if (start.output_classes.contains(static_cast<ObjectClass>(c)))
        out.push_back({k.name + "." + std::string(kClassNames[c]), &k});
    }
  }
  return out;
}

double to_x(const SearchKey& k, double v) {
  v = std::clamp(v, k.lo, k.hi);
  return k.multiplicative ? std::log(v) : v;
}

double from_x(const SearchKey& k, double x) {
  return std::clamp(k.multiplicative ? std::exp(x) : x, k.lo, k.hi);
}

// `start` with every coordinate NLopt moved from `x0` set from x (one it left keeps the start's exact
// value: exp(log(v)) need not be v, and a disabled threshold is no 0); nullopt when validate refuses it.
std::optional<tracking::TrackerConfig> config_at(tracking::TrackerConfig config,
                                                 const std::vector<Coordinate>& coords,
                                                 const std::vector<double>& x0,
                                                 const std::vector<double>& x) {
  try {
    for (std::size_t i = 0; i < coords.size(); ++i) {
      if (x[i] == x0[i]) continue;
      tracking::set_parameter(config, coords[i].parameter, fmt::format("{}", from_x(*coords[i].key, x[i])));
    }
    tracking::validate(config);
  } catch (const ConfigError&) {
    return std::nullopt;
  }
  return config;
}

// The one table of the methods: their names (tune --search) and NLopt's algorithms.
struct MethodEntry {
  std::string_view name;
  NloptMethod method;
  nlopt::algorithm algorithm;
};
constexpr std::array<MethodEntry, 3> kMethods = {
    {{"bobyqa", NloptMethod::bobyqa, nlopt::LN_BOBYQA},
     {"neldermead", NloptMethod::neldermead, nlopt::LN_NELDERMEAD},
     {"sbplx", NloptMethod::sbplx, nlopt::LN_SBPLX}}};

const MethodEntry& entry_of(NloptMethod m) {
  return *std::find_if(kMethods.begin(), kMethods.end(), [m](const MethodEntry& e) { return e.method == m; });
}

// What the objective shares with the search: the best config so far and why it stopped.
struct Objective {
  const tracking::TrackerConfig* start;
  const std::vector<Coordinate>* coords;
  const std::vector<double>* x0;
  const BatchEvaluator* evaluate;
  const std::function<void(const SearchProgress&)>* progress;
  nlopt::opt* opt;
  SearchResult best;
  std::exception_ptr error;
};

// Minimised: the overall score, negated. A refused combination scores as the worst possible config.
double objective(const std::vector<double>& x, std::vector<double>& /*gradient*/, void* data) {
  auto& o = *static_cast<Objective*>(data);
  try {
    const auto config = config_at(*o.start, *o.coords, *o.x0, x);
    if (!config) return 1.0;
    const auto scores = (*o.evaluate)({*config});
    if (!scores.front()) {
      o.best.budget_spent = true;
      o.opt->force_stop();
      return 1.0;
    }
    ++o.best.evaluations;
    const Score& s = *scores.front();
    const bool improved = std::isfinite(s.overall) && s.overall > o.best.score.overall + 1e-12;
    if (improved) {
      o.best.config = *config;
      o.best.score = s;
    }
    // Logged when the best improves and every 10th evaluation: one line per evaluation floods small sets.
    if (*o.progress && (improved || o.best.evaluations % 10 == 0))
      (*o.progress)({0, "", o.best.evaluations, o.best.score.overall});
    return std::isfinite(s.overall) ? -s.overall : 1.0;
  } catch (...) {
    // NLopt's C++ wrapper would turn this into "nlopt failure": kept and rethrown after optimize().
    o.error = std::current_exception();
    o.opt->force_stop();
    return 1.0;
  }
}

}  // namespace

std::optional<NloptMethod> nlopt_method(std::string_view name) {
  for (const auto& e : kMethods)
    if (e.name == name) return e.method;
  return std::nullopt;
}

SearchResult nlopt_search(const tracking::TrackerConfig& start, const Score& start_score,
                          const std::vector<SearchKey>& keys, const BatchEvaluator& evaluate,
                          NloptMethod method, std::size_t max_evaluations,
                          const std::function<void(const SearchProgress&)>& progress) {
  const std::vector<Coordinate> coords = coordinates(start, keys);
  const auto n = static_cast<unsigned>(coords.size());
  std::vector<double> x(n), lower(n), upper(n), step(n), tolerance(n);
  for (unsigned i = 0; i < n; ++i) {
    const SearchKey& k = *coords[i].key;
    x[i] = to_x(k, key_value(start, coords[i].parameter));
    lower[i] = to_x(k, k.lo);
    upper[i] = to_x(k, k.hi);
    step[i] = k.multiplicative ? std::log(k.first_step) : k.first_step;
    tolerance[i] = step[i] / 64.0;  // a coordinate is refined to 1/64 of its first step
  }
  const std::vector<double> x0 = x;
  Objective o{
      &start, &coords, &x0, &evaluate, &progress, nullptr, SearchResult{start, start_score, 0, 0, false},
      nullptr};
  if (coords.empty() || max_evaluations == 0) return o.best;
  const std::string_view name = entry_of(method).name;
  try {
    nlopt::opt opt(entry_of(method).algorithm, n);
    o.opt = &opt;
    opt.set_min_objective(objective, &o);
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    opt.set_initial_step(step);
    opt.set_xtol_abs(tolerance);
    opt.set_maxeval(static_cast<int>(std::min<std::size_t>(max_evaluations, 1u << 30)));
    double minimum = 0.0;
    opt.optimize(x, minimum);
  } catch (const nlopt::forced_stop&) {
    // the budget, or an error kept in o.error
  } catch (const nlopt::roundoff_limited&) {
    // converged as far as the objective's resolution allows
  } catch (const std::exception& e) {
    // NLopt's own failure (its result codes as exceptions): what was found so far is kept, as when the
    // budget ends, rather than lost with every evaluation (a resumed tune would retrace to it again).
    if (o.error) std::rethrow_exception(o.error);
    if (o.best.evaluations == 0)
      throw Error(fmt::format("tune --search {}: NLopt failed: {}", name, e.what()));
    spdlog::warn("tune --search {}: NLopt stopped: {}; keeping the best of {} configs", name, e.what(),
                 o.best.evaluations);
  }
  if (o.error) std::rethrow_exception(o.error);
  return o.best;
}

}  // namespace scoretrack::tune
