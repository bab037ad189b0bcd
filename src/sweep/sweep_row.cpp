#include "scoretrack/sweep/sweep_row.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/nan.hpp"

namespace scoretrack::sweep {
namespace {

constexpr const char* kExtraKey = "extra_metrics";

nlohmann::json row_number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

// Grid values as typed JSON (numbers, null for none, booleans, strings) so that plots read numbers.
nlohmann::json typed_value(const std::string& s) {
  if (s == "none" || s == "null") return nullptr;
  if (s == "true" || s == "false") return s == "true";
  double d = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), d);
  if (ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(d)) {
    if (s.find_first_of(".eE") == std::string::npos) return static_cast<long long>(d);
    return d;
  }
  return s;
}

std::string text_value(const nlohmann::json& v) {
  if (v.is_null()) return "none";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

double read_number(const nlohmann::json& obj, std::string_view key, const std::string& source,
                   const std::string& place) {
  const auto it = obj.find(key);
  if (it == obj.end()) throw InputError(source, place, concat("missing \"", key, "\""));
  if (it->is_null()) return kNaN;
  if (!it->is_number()) throw InputError(source, place, concat("\"", key, "\" must be a number or null"));
  return it->get<double>();
}

}  // namespace

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

ExtraRowMetrics make_extra_row_metrics(const eval::ExtraMetrics& extra) {
  ExtraRowMetrics m;
  for (std::size_t k = 0; k < kNumExtraMetrics; ++k)
    m.means[k] = eval::extra_metric_value(extra.hota_mean, extra.identity_mean, k);
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    const auto& e = extra.classes[c];
    m.class_hota[c] = e.evaluated ? eval::extra_metric_value(e.hota, e.identity, kExtraHota) : kNaN;
    m.class_idf1[c] = e.evaluated ? eval::extra_metric_value(e.hota, e.identity, kExtraIdf1) : kNaN;
  }
  return m;
}

SweepRow make_row(std::uint64_t index, std::vector<std::pair<std::string, std::string>> params,
                  nlohmann::json config, const eval::EvalResult& result, const eval::ExtraMetrics* extra) {
  SweepRow row;
  row.index = index;
  row.params = std::move(params);
  row.config = std::move(config);
  row.metrics = result.aggregated;
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    row.class_amota[c] = result.label_metrics[eval::metric_index(eval::Metric::amota)][c];
    row.class_mota[c] = result.label_metrics[eval::metric_index(eval::Metric::mota)][c];
  }
  if (extra) row.extra = make_extra_row_metrics(*extra);
  return row;
}

nlohmann::ordered_json extra_metrics_json(const ExtraRowMetrics& m) {
  // As metrics_summary.json's "extra_metrics": per-class values under "label_metrics", then the means.
  nlohmann::ordered_json extra, labels, hota = nlohmann::ordered_json::object(),
                                        idf1 = nlohmann::ordered_json::object();
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    hota[std::string(kClassNames[c])] = row_number_or_null(m.class_hota[c]);
    idf1[std::string(kClassNames[c])] = row_number_or_null(m.class_idf1[c]);
  }
  labels["hota"] = hota;
  labels["idf1"] = idf1;
  extra["label_metrics"] = labels;
  for (std::size_t k = 0; k < kNumExtraMetrics; ++k)
    extra[std::string(eval::kExtraMetricNames[k])] = row_number_or_null(m.means[k]);
  return extra;
}

std::string config_key(const nlohmann::json& config) {
  return config.dump();
}

std::string to_jsonl_line(const SweepRow& row) {
  nlohmann::ordered_json j;
  j["index"] = row.index;
  nlohmann::ordered_json params = nlohmann::ordered_json::object();
  for (const auto& [name, value] : row.params) params[name] = typed_value(value);
  j["params"] = params;
  nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
  for (std::size_t k = 0; k < eval::kNumMetrics; ++k)
    metrics[std::string(eval::kMetricNames[k])] = row_number_or_null(row.metrics[k]);
  j["metrics"] = metrics;
  nlohmann::ordered_json amota = nlohmann::ordered_json::object(), mota = nlohmann::ordered_json::object();
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    amota[std::string(kClassNames[c])] = row_number_or_null(row.class_amota[c]);
    mota[std::string(kClassNames[c])] = row_number_or_null(row.class_mota[c]);
  }
  j["amota"] = amota;
  j["mota"] = mota;
  if (row.extra) j[kExtraKey] = extra_metrics_json(*row.extra);
  j["config"] = row.config;
  return j.dump() + "\n";
}

SweepRow row_from_json(const nlohmann::json& j, const std::string& source, const std::string& place) {
  if (!j.is_object()) throw InputError(source, place, "a results row must be a JSON object");
  SweepRow row;
  const auto index = j.find("index");
  if (index == j.end() || !index->is_number_unsigned()) throw InputError(source, place, "missing \"index\"");
  row.index = index->get<std::uint64_t>();
  const auto params = j.find("params");
  if (params == j.end() || !params->is_object()) throw InputError(source, place, "missing \"params\" object");
  for (const auto& [name, v] : params->items()) row.params.emplace_back(name, text_value(v));
  const auto config = j.find("config");
  if (config == j.end() || !config->is_object()) throw InputError(source, place, "missing \"config\" object");
  row.config = *config;
  const auto metrics = j.find("metrics");
  if (metrics == j.end() || !metrics->is_object())
    throw InputError(source, place, "missing \"metrics\" object");
  for (std::size_t k = 0; k < eval::kNumMetrics; ++k) {
    row.metrics[k] = read_number(*metrics, eval::kMetricNames[k], source, place + " metrics");
  }
  for (const auto& [key, dst] : {std::pair{"amota", &row.class_amota}, std::pair{"mota", &row.class_mota}}) {
    const auto obj = j.find(key);
    if (obj == j.end() || !obj->is_object())
      throw InputError(source, place, concat("missing \"", key, "\" object"));
    for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
      (*dst)[c] = read_number(*obj, kClassNames[c], source, concat(place, " ", key));
    }
  }
  const auto extra = j.find(kExtraKey);
  if (extra != j.end()) {
    const std::string at = concat(place, " ", kExtraKey);
    if (!extra->is_object()) throw InputError(source, place, concat("\"", kExtraKey, "\" must be an object"));
    ExtraRowMetrics m;
    for (std::size_t k = 0; k < kNumExtraMetrics; ++k)
      m.means[k] = read_number(*extra, eval::kExtraMetricNames[k], source, at);
    const auto labels = extra->find("label_metrics");
    if (labels == extra->end() || !labels->is_object())
      throw InputError(source, at, "missing \"label_metrics\" object");
    for (const auto& [key, dst] : {std::pair{"hota", &m.class_hota}, std::pair{"idf1", &m.class_idf1}}) {
      const auto obj = labels->find(key);
      if (obj == labels->end() || !obj->is_object())
        throw InputError(source, at, concat("missing \"label_metrics\" \"", key, "\" object"));
      for (std::size_t c = 0; c < kNumTrackingClasses; ++c)
        (*dst)[c] = read_number(*obj, kClassNames[c], source, concat(at, " label_metrics ", key));
    }
    row.extra = m;
  }
  return row;
}

SweepRow row_from_json(const nlohmann::ordered_json& j, const std::string& source, const std::string& place) {
  SweepRow row = row_from_json(nlohmann::json(j), source, place);
  // The parameters in the order they were written (the grid's axis order), which the CSV columns follow.
  row.params.clear();
  for (const auto& [name, v] : j.at("params").items())
    row.params.emplace_back(name, text_value(nlohmann::json(v)));
  return row;
}

std::string csv_header(const std::vector<std::string>& param_names, bool extra_columns) {
  std::string s = "index";
  for (const auto& p : param_names) s += "," + p;
  for (const auto m : eval::kMetricNames) s += concat(",", m);
  for (const auto c : std::array<std::string_view, 2>{"amota", "mota"}) {
    for (std::size_t k = 0; k < kNumTrackingClasses; ++k) s += concat(",", c, ".", kClassNames[k]);
  }
  if (extra_columns) {
    for (const auto m : eval::kExtraMetricNames) s += concat(",", m);
    for (const auto c : std::array<std::string_view, 2>{"hota", "idf1"}) {
      for (std::size_t k = 0; k < kNumTrackingClasses; ++k) s += concat(",", c, ".", kClassNames[k]);
    }
  }
  return s + "\n";
}

std::string csv_line(const SweepRow& row, const std::vector<std::string>& param_names, bool extra_columns) {
  std::string s = std::to_string(row.index);
  for (const auto& p : param_names) {
    s += ",";
    for (const auto& [name, value] : row.params) {
      if (name != p) continue;
      // Values are numbers or plain words; quote anything that could break the CSV.
      if (value.find_first_of(",\"\n") != std::string::npos) {
        std::string q = "\"";
        for (char ch : value) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
        s += q + "\"";
      } else {
        s += value;
      }
    }
  }
  for (const double v : row.metrics) s.append(1, ',').append(format_number(v));
  for (const double v : row.class_amota) s.append(1, ',').append(format_number(v));
  for (const double v : row.class_mota) s.append(1, ',').append(format_number(v));
  if (extra_columns) {
    const ExtraRowMetrics none = [] {
      ExtraRowMetrics m;
      m.means.fill(kNaN);
      m.class_hota.fill(kNaN);
      m.class_idf1.fill(kNaN);
      return m;
    }();
    const ExtraRowMetrics& e = row.extra ? *row.extra : none;
    for (const double v : e.means) s.append(1, ',').append(format_number(v));
    for (const double v : e.class_hota) s.append(1, ',').append(format_number(v));
    for (const double v : e.class_idf1) s.append(1, ',').append(format_number(v));
  }
  return s + "\n";
}

bool higher_is_better(eval::Metric m) {
  using eval::Metric;
  switch (m) {
    case Metric::amota:
    case Metric::recall:
    case Metric::motar:
    case Metric::mota:
    case Metric::mt:
    case Metric::tp:
    case Metric::gt:
      return true;
    default:
      return false;
  }
}

}  // namespace scoretrack::sweep
