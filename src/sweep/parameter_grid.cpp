#include "scoretrack/sweep/parameter_grid.hpp"

#include <spdlog/spdlog.h>
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/core/presets.hpp"
#include "scoretrack/io/json_parse.hpp"

namespace scoretrack::sweep {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

double parse_number(std::string_view text, const std::string& source, std::string_view what) {
  double v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v)) {
    throw ConfigError(concat(source, ": range ", what, " '", excerpt(text), "' is not a number"));
  }
  return v;
}

bool looks_integer(std::string_view s) {
  return s.find_first_of(".eE") == std::string_view::npos;
}

std::vector<std::string> split_commas(std::string_view list, const std::string& source,
                                      std::string_view name) {
  std::vector<std::string> out;
  while (true) {
    const auto comma = list.find(',');
    const auto item = trim(list.substr(0, comma));
    if (item.empty()) throw ConfigError(concat(source, ": ", excerpt(name), ": empty value in list"));
    out.emplace_back(item);
    if (comma == std::string_view::npos) break;
    list.remove_prefix(comma + 1);
  }
  return out;
}

// A range "a:b:s" or a comma list.
std::vector<std::string> values_from_text(std::string_view text, const std::string& source,
                                          std::string_view name) {
  text = trim(text);
  if (text.empty()) throw ConfigError(concat(source, ": ", excerpt(name), ": no values"));
  if (text.find(':') == std::string_view::npos) return split_commas(text, source, name);
  std::vector<std::string_view> parts;
  std::string_view rest = text;
  while (true) {
    const auto colon = rest.find(':');
    parts.push_back(trim(rest.substr(0, colon)));
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  if (parts.size() != 3) {
    throw ConfigError(
        concat(source, ": ", excerpt(name), ": a range is START:STOP:STEP, got '", excerpt(text), "'"));
  }
  return range_values(parts[0], parts[1], parts[2], concat(source, ": ", name));
}

// decay, score_update and score_model act in the score lifecycle only, and validate refuses them in the
// count one: each combination of the grid's values of these keys and lifecycle is applied to the base and
// validated (the other axes cannot change the outcome), so that a grid with any such point is refused as a
// whole, before any work and in every shard alike. At most the grid's size, which --max-configs bounds.
void check_lifecycle_keys(const tracking::TrackerConfig& base, const std::vector<GridAxis>& axes) {
  constexpr std::array<std::string_view, 4> kKeys = {"lifecycle", "decay", "score_update", "score_model"};
  std::vector<const GridAxis*> coupled;
  for (const auto& a : axes) {
    if (std::find(kKeys.begin(), kKeys.end(), a.name) != kKeys.end()) coupled.push_back(&a);
  }
  std::vector<std::size_t> at(coupled.size(), 0);
  while (true) {
    tracking::TrackerConfig probe = base;
    std::string point;
    try {
      for (std::size_t k = 0; k < coupled.size(); ++k) {
        const std::string& v = coupled[k]->values[at[k]];
        point += concat(point.empty() ? "" : " ", excerpt(coupled[k]->name), "=", excerpt(v));
        tracking::set_parameter(probe, coupled[k]->name, v);
      }
      tracking::validate(probe);
    } catch (const ConfigError& e) {
      throw ConfigError(concat("grid: ", point.empty() ? "the base config" : point, ": ", e.what()));
    }
    std::size_t k = coupled.size();
    while (k > 0 && ++at[k - 1] == coupled[k - 1]->values.size()) at[--k] = 0;
    if (k == 0) return;
  }
}

}  // namespace

std::string canonical_parameter(std::string_view name) {
  if (name == "activation") return "activation_threshold";
  if (name == "deletion") return "deletion_threshold";
  if (name == "detection") return "detection_threshold";
  return std::string(name);
}

std::vector<std::string> range_values(std::string_view start_text, std::string_view stop_text,
                                      std::string_view step_text, const std::string& source) {
  const double start = parse_number(start_text, source, "start");
  const double stop = parse_number(stop_text, source, "stop");
  const double step = parse_number(step_text, source, "step");
  if (!(step > 0))
    throw ConfigError(concat(source, ": range step must be > 0, got '", excerpt(step_text), "'"));
  if (stop < start) {
    throw ConfigError(
        concat(source, ": empty range (stop ", excerpt(stop_text), " < start ", excerpt(start_text), ")"));
  }
  // Tolerance relative to the step: 0:0.3:0.1 must include 0.3 although 3 * 0.1 > 0.3.
  const double steps = std::floor((stop - start) / step + 1e-9);
  if (steps > 1e6) throw ConfigError(concat(source, ": range has more than a million values"));
  const bool integers = looks_integer(start_text) && looks_integer(stop_text) && looks_integer(step_text);
  std::vector<std::string> out;
  for (long k = 0; k <= static_cast<long>(steps); ++k) {
    const double v = start + static_cast<double>(k) * step;
    char buf[64];
    if (integers)
      std::snprintf(buf, sizeof buf, "%.0f", v);
    else
      std::snprintf(buf, sizeof buf, "%.12g", v);
    std::string s(buf);
    if (s == "-0") s = "0";
    out.push_back(s);
  }
  return out;
}

GridAxis parse_axis(std::string_view spec, const std::string& source) {
  const auto eq = spec.find('=');
  if (eq == std::string_view::npos) {
    throw ConfigError(concat(source,
                             ": expected NAME=VALUES (a range START:STOP:STEP or a list A,B,C), got '",
                             excerpt(spec), "'"));
  }
  const auto name = trim(spec.substr(0, eq));
  if (name.empty()) throw ConfigError(concat(source, ": missing parameter name in '", excerpt(spec), "'"));
  GridAxis axis;
  axis.name = canonical_parameter(name);
  axis.values = values_from_text(spec.substr(eq + 1), source, name);
  return axis;
}

std::vector<GridAxis> axes_from_json(const nlohmann::ordered_json& j, const std::string& source) {
  if (!j.is_object()) throw ConfigError(source + ": a grid file must be a JSON object {parameter: values}");
  std::vector<GridAxis> axes;
  for (const auto& [key, v] : j.items()) {
    GridAxis axis;
    axis.name = canonical_parameter(key);
    if (v.is_string()) {
      axis.values = values_from_text(v.get<std::string>(), source, key);
    } else if (v.is_array()) {
      if (v.empty()) throw ConfigError(concat(source, ": \"", excerpt(key), "\": no values"));
      for (const auto& e : v) {
        if (e.is_string())
          axis.values.push_back(e.get<std::string>());
        else if (e.is_null())
          axis.values.emplace_back("none");
        else if (e.is_number() || e.is_boolean())
          axis.values.push_back(e.dump());
        else
          throw ConfigError(
              concat(source, ": \"", excerpt(key), "\": values must be numbers, strings or null"));
      }
    } else if (v.is_number()) {
      axis.values.push_back(v.dump());
    } else {
      throw ConfigError(
          concat(source, ": \"", excerpt(key), "\": expected a range string, a list string or an array"));
    }
    axes.push_back(std::move(axis));
  }
  return axes;
}

std::vector<GridAxis> load_grid_file(const std::filesystem::path& name_or_path) {
  const ConfigText grid = read_config_text(name_or_path.string(), PresetKind::grid);
  if (!grid.warning.empty()) spdlog::warn("{}", grid.warning);
  nlohmann::ordered_json j;
  try {
    // A repeated axis is refused (as a repeated --grid is), as is any key given twice.
    j = io::parse_json<nlohmann::ordered_json>(grid.text, grid.source, io::JsonKind::config);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(grid.source + ": malformed JSON at byte " + std::to_string(e.byte));
  } catch (const nlohmann::json::exception&) {  // out_of_range: a number beyond double's range
    throw ConfigError(grid.source + ": a number is out of range");
  }
  return axes_from_json(j, grid.source);
}

ParameterGrid::ParameterGrid(tracking::TrackerConfig base, std::vector<GridAxis> axes)
    : base_(std::move(base)), axes_(std::move(axes)) {
  size_ = 1;
  for (const auto& a : axes_) {
    if (a.values.empty()) throw ConfigError("grid axis " + excerpt(a.name) + " has no values");
    if (size_ > std::numeric_limits<std::uint64_t>::max() / a.values.size()) {
      size_ = std::numeric_limits<std::uint64_t>::max();  // saturate: make_grid rejects it
      return;
    }
    size_ *= a.values.size();
  }
}

std::vector<std::size_t> ParameterGrid::coordinates(std::uint64_t index) const {
  std::vector<std::size_t> c(axes_.size());
  for (std::size_t k = axes_.size(); k-- > 0;) {
    const auto n = axes_[k].values.size();
    c[k] = static_cast<std::size_t>(index % n);
    index /= n;
  }
  return c;
}

std::vector<std::pair<std::string, std::string>> ParameterGrid::parameters(std::uint64_t index) const {
  const auto c = coordinates(index);
  std::vector<std::pair<std::string, std::string>> out;
  out.reserve(axes_.size());
  for (std::size_t k = 0; k < axes_.size(); ++k) out.emplace_back(axes_[k].name, axes_[k].values[c[k]]);
  return out;
}

tracking::TrackerConfig ParameterGrid::config(std::uint64_t index) const {
  tracking::TrackerConfig c = base_;
  for (const auto& [name, value] : parameters(index)) tracking::set_parameter(c, name, value);
  tracking::validate(c);
  return c;
}

ParameterGrid make_grid(tracking::TrackerConfig base, std::vector<GridAxis> axes, std::uint64_t max_configs) {
  std::set<std::string> seen;
  for (const auto& a : axes) {
    if (!seen.insert(a.name).second)
      throw ConfigError("grid: parameter " + excerpt(a.name) + " is given twice");
    if (a.values.empty()) throw ConfigError("grid: parameter " + excerpt(a.name) + " has no values");
    // As `track --set preset=`: a preset replaces the whole config, so the base config and the values
    // of the other axes would be silently discarded.
    if (a.name == "preset")
      throw ConfigError("grid: parameter " + excerpt(a.name) +
                        " would replace the whole config (discarding the base config and the other axes); "
                        "run one sweep per preset with --config NAME");
  }
  ParameterGrid grid(base, axes);
  // Before any value is checked: checking a million values of a grid that is refused anyway takes long.
  if (grid.size() > max_configs) {
    throw ConfigError("grid has " + std::to_string(grid.size()) +
                      " configurations, more than --max-configs " + std::to_string(max_configs));
  }
  for (const auto& a : grid.axes()) {
    std::set<std::string> distinct;
    for (const auto& v : a.values) {
      if (!distinct.insert(v).second)
        throw ConfigError("grid: parameter " + excerpt(a.name) + " lists " + excerpt(v) + " twice");
      tracking::TrackerConfig probe = base;
      try {
        tracking::set_parameter(probe, a.name, v);
      } catch (const ConfigError& e) {
        throw ConfigError(concat("grid: ", excerpt(a.name), "=", excerpt(v), ": ", e.what()));
      }
    }
  }
  check_lifecycle_keys(base, grid.axes());
  return grid;
}

Shard parse_shard(std::string_view text) {
  const auto slash = text.find('/');
  auto bad = [&] {
    return ConfigError(concat("--shard expects I/N with 0 <= I < N, got '", excerpt(text), "'"));
  };
  if (slash == std::string_view::npos) throw bad();
  Shard s;
  const auto a = text.substr(0, slash), b = text.substr(slash + 1);
  auto r1 = std::from_chars(a.data(), a.data() + a.size(), s.index);
  auto r2 = std::from_chars(b.data(), b.data() + b.size(), s.count);
  if (a.empty() || b.empty() || r1.ec != std::errc() || r1.ptr != a.data() + a.size() ||
      r2.ec != std::errc() || r2.ptr != b.data() + b.size() || s.count == 0 || s.index >= s.count) {
    throw bad();
  }
  return s;
}

}  // namespace scoretrack::sweep
