#include "scoretrack/eval/metrics_output.hpp"

#include <cmath>
#include <cstdio>

#include "scoretrack/core/error.hpp"
#include "scoretrack/eval/extra_metrics_output.hpp"
#include "scoretrack/eval/python_json.hpp"

namespace scoretrack::eval {
namespace {

// TrackingMetricData.serialize: confidence, recall_hypo, then the per-threshold metrics.
constexpr std::array<Metric, 15> kDetailMetrics = {Metric::recall, Metric::motar, Metric::gt, Metric::mota,
                                                   Metric::motp,   Metric::mt,    Metric::ml, Metric::faf,
                                                   Metric::tp,     Metric::fp,    Metric::fn, Metric::ids,
                                                   Metric::frag,   Metric::tid,   Metric::lgd};

void append_key(std::string& out, std::string_view key, int level, bool first) {
  if (!first) out.push_back(',');
  append_newline_indent(out, level);
  append_json_string(out, key);
  out.append(": ");
}

void append_array(std::string& out, const std::vector<double>& values, int level, bool integral = false) {
  if (values.empty()) {
    out.append("[]");
    return;
  }
  out.push_back('[');
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) out.push_back(',');
    append_newline_indent(out, level + 1);
    if (integral && std::isfinite(values[i]))
      out.append(std::to_string(static_cast<long long>(values[i])));
    else
      out.append(python_float(values[i]));
  }
  append_newline_indent(out, level);
  out.push_back(']');
}

void append_label_metrics(std::string& out, const EvalResult& r, int level) {
  out.push_back('{');
  for (std::size_t k = 0; k < kNumMetrics; ++k) {
    append_key(out, kMetricNames[k], level + 1, k == 0);
    out.push_back('{');
    for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
      append_key(out, kClassNames[c], level + 2, c == 0);
      out.append(python_float(r.label_metrics[k][c]));
    }
    append_newline_indent(out, level + 1);
    out.push_back('}');
  }
  append_newline_indent(out, level);
  out.push_back('}');
}

void append_aggregated(std::string& out, const EvalResult& r, int level) {
  for (std::size_t k = 0; k < kNumMetrics; ++k) {
    append_key(out, kMetricNames[k], level, false);
    out.append(python_float(r.aggregated[k]));
  }
}

std::string format_value(Metric m, double v) {
  char buf[64];
  if (std::isnan(v)) {
    std::snprintf(buf, sizeof buf, "nan");
    return buf;
  }
  switch (m) {
    case Metric::amota:
    case Metric::amotp:
    case Metric::motar:
    case Metric::recall:
    case Metric::mota:
    case Metric::motp:
      std::snprintf(buf, sizeof buf, "%.3f", v);
      break;
    case Metric::tid:
    case Metric::lgd:
      std::snprintf(buf, sizeof buf, "%.2f", v);
      break;
    case Metric::faf:
      std::snprintf(buf, sizeof buf, "%.1f", v);
      break;
    default:
      std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(std::trunc(v)));
  }
  return buf;
}

}  // namespace

std::string metrics_summary_json(const EvalResult& r, const ExtraMetrics* extra) {
  std::string out = "{";
  append_key(out, "label_metrics", 1, true);
  append_label_metrics(out, r, 1);
  append_key(out, "eval_time", 1, false);
  out.append(python_float(r.eval_time));
  append_key(out, "cfg", 1, false);
  append_python_json(out, r.cfg, 1);
  append_aggregated(out, r, 1);
  append_key(out, "meta", 1, false);
  nlohmann::ordered_json meta;
  try {
    meta = nlohmann::ordered_json::parse(r.meta_json);
  } catch (const nlohmann::json::exception&) {
    throw Error("results meta is not valid JSON");
  }
  append_python_json(out, meta, 1);
  if (extra) {
    append_key(out, "extra_metrics", 1, false);
    append_extra_metrics_json(out, *extra, 1);
  }
  append_newline_indent(out, 0);
  out.push_back('}');
  return out;
}

std::string metrics_details_json(const EvalResult& r) {
  std::string out = "{";
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    append_key(out, kClassNames[c], 1, c == 0);
    const ClassMetricData& md = r.details[c];
    out.push_back('{');
    append_key(out, "confidence", 2, true);
    append_array(out, md.confidence, 2);
    append_key(out, "recall_hypo", 2, false);
    append_array(out, md.recall_hypo, 2);
    for (const Metric m : kDetailMetrics) {
      append_key(out, metric_name(m), 2, false);
      append_array(out, md[m], 2, md.integral[metric_index(m)]);
    }
    append_newline_indent(out, 1);
    out.push_back('}');
  }
  append_newline_indent(out, 0);
  out.push_back('}');
  return out;
}

std::string format_metrics_table(const EvalResult& r) {
  std::string out = "\n### Final results ###\n\nPer-class results:\n\t\t";
  for (std::size_t k = 0; k < kNumMetrics; ++k) {
    if (k) out.push_back('\t');
    for (const char ch : kMetricNames[k]) out.push_back(static_cast<char>(ch - 'a' + 'A'));
  }
  out.push_back('\n');
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    std::string name(kClassNames[c].substr(0, 7));
    name.resize(8, ' ');
    out.append(name);
    for (std::size_t k = 0; k < kNumMetrics; ++k) {
      const double v = r.label_metrics[k][c];
      out.push_back('\t');
      out.append(std::isnan(v) ? std::string("nan") : format_value(static_cast<Metric>(k), v));
    }
    out.push_back('\n');
  }
  out.append("\nAggregated results:\n");
  for (std::size_t k = 0; k < kNumMetrics; ++k) {
    for (const char ch : kMetricNames[k]) out.push_back(static_cast<char>(ch - 'a' + 'A'));
    out.push_back('\t');
    out.append(format_value(static_cast<Metric>(k), r.aggregated[k]));
    out.push_back('\n');
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "Eval time: %.1fs\n", r.eval_time);
  out.append(buf);
  return out;
}

std::string per_scene_metrics_json(const std::vector<std::pair<std::string, EvalResult>>& scenes,
                                   const ExtraMetrics* extra) {
  if (extra && extra->scenes.size() != scenes.size())
    throw Error("per-scene extra metrics: scene count differs");
  std::string out = "{";
  bool first = true;
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    const auto& [name, r] = scenes[s];
    append_key(out, name, 1, first);
    first = false;
    out.push_back('{');
    append_key(out, "label_metrics", 2, true);
    append_label_metrics(out, r, 2);
    append_aggregated(out, r, 2);
    if (extra) {
      append_key(out, "extra_metrics", 2, false);
      append_extra_scene_json(out, extra->scenes[s], 2);
    }
    append_newline_indent(out, 1);
    out.push_back('}');
  }
  if (!first) append_newline_indent(out, 0);
  out.push_back('}');
  return out;
}

}  // namespace scoretrack::eval
