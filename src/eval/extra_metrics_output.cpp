#include "scoretrack/eval/extra_metrics_output.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>

#include "scoretrack/core/nan.hpp"
#include "scoretrack/eval/python_json.hpp"

namespace scoretrack::eval {
namespace {

constexpr std::size_t kFirstCount = 11;  // idtp, idfp, idfn are counts

void append_extra_key(std::string& out, std::string_view key, int level, bool first) {
  if (!first) out.push_back(',');
  append_newline_indent(out, level);
  append_json_string(out, key);
  out.append(": ");
}

void append_number(std::string& out, double v, bool count) {
  if (count && std::isfinite(v))
    out.append(std::to_string(static_cast<long long>(v)));
  else
    out.append(python_float(v));
}

template <typename ClassArray>
void append_label_metrics(std::string& out, const ClassArray& classes, int level) {
  out.push_back('{');
  for (std::size_t k = 0; k < kExtraMetricNames.size(); ++k) {
    append_extra_key(out, kExtraMetricNames[k], level + 1, k == 0);
    out.push_back('{');
    for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
      append_extra_key(out, kClassNames[c], level + 2, c == 0);
      const auto& e = classes[c];
      append_number(out, e.evaluated ? extra_metric_value(e.hota, e.identity, k) : kNaN, k >= kFirstCount);
    }
    append_newline_indent(out, level + 1);
    out.push_back('}');
  }
  append_newline_indent(out, level);
  out.push_back('}');
}

void append_means(std::string& out, const HotaResult& hota, const IdentityResult& identity, int level) {
  for (std::size_t k = 0; k < kExtraMetricNames.size(); ++k) {
    append_extra_key(out, kExtraMetricNames[k], level, false);
    append_number(out, extra_metric_value(hota, identity, k), k >= kFirstCount);
  }
}

void append_array(std::string& out, const HotaArray& a) {
  out.push_back('[');
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (i) out.append(", ");
    out.append(python_float(a[i]));
  }
  out.push_back(']');
}

std::string cell(double v, bool count) {
  char buf[32];
  if (std::isnan(v))
    std::snprintf(buf, sizeof buf, "nan");
  else if (count)
    std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(v));
  else
    std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

std::string row(std::string name, const HotaResult& hota, const IdentityResult& identity, bool evaluated) {
  name.resize(std::max<std::size_t>(name.size(), 8), ' ');
  std::string out = name;
  for (std::size_t k = 0; k < kExtraMetricNames.size(); ++k) {
    out.push_back('\t');
    out.append(cell(evaluated ? extra_metric_value(hota, identity, k) : kNaN, k >= kFirstCount));
  }
  return out;
}

}  // namespace

double extra_metric_value(const HotaResult& h, const IdentityResult& id, std::size_t k) {
  switch (k) {
    case 0:
      return alpha_mean(h.hota);
    case 1:
      return alpha_mean(h.det_a);
    case 2:
      return alpha_mean(h.ass_a);
    case 3:
      return alpha_mean(h.det_re);
    case 4:
      return alpha_mean(h.det_pr);
    case 5:
      return alpha_mean(h.ass_re);
    case 6:
      return alpha_mean(h.ass_pr);
    case 7:
      return alpha_mean(h.loc_a);
    case 8:
      return id.idf1;
    case 9:
      return id.idp;
    case 10:
      return id.idr;
    case 11:
      return id.idtp;
    case 12:
      return id.idfp;
    default:
      return id.idfn;
  }
}

void append_extra_metrics_json(std::string& out, const ExtraMetrics& m, int level) {
  out.push_back('{');
  append_extra_key(out, "definition", level + 1, true);
  append_json_string(out,
                     "TrackEval HOTA (means over alpha) and Identity (alpha 0.5); similarity max(0, 1 - d / "
                     "dist_th_tp) on the devkit's boxes; per class at its best-MOTA score threshold; each "
                     "scene a sequence; means over the classes with GT");
  append_extra_key(out, "label_metrics", level + 1, false);
  append_label_metrics(out, m.classes, level + 1);
  append_extra_key(out, "score_threshold", level + 1, false);
  out.push_back('{');
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    append_extra_key(out, kClassNames[c], level + 2, c == 0);
    const auto& e = m.classes[c];
    // null: no threshold, every prediction of the class counts.
    if (!e.evaluated)
      out.append("NaN");
    else if (e.threshold)
      out.append(python_float(*e.threshold));
    else
      out.append("null");
  }
  append_newline_indent(out, level + 1);
  out.push_back('}');
  append_means(out, m.hota_mean, m.identity_mean, level + 1);
  append_extra_key(out, "per_alpha", level + 1, false);
  out.push_back('{');
  append_extra_key(out, "alpha", level + 2, true);
  append_array(out, hota_alphas());
  const std::pair<std::string_view, HotaArray HotaResult::*> arrays[] = {{"hota", &HotaResult::hota},
                                                                         {"deta", &HotaResult::det_a},
                                                                         {"assa", &HotaResult::ass_a},
                                                                         {"loca", &HotaResult::loc_a}};
  for (const auto& [name, field] : arrays) {
    append_extra_key(out, name, level + 2, false);
    out.push_back('{');
    for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
      if (!m.classes[c].evaluated) continue;
      append_extra_key(out, kClassNames[c], level + 3, out.back() == '{');
      append_array(out, m.classes[c].hota.*field);
    }
    append_extra_key(out, "mean", level + 3, out.back() == '{');
    append_array(out, m.hota_mean.*field);
    append_newline_indent(out, level + 2);
    out.push_back('}');
  }
  append_newline_indent(out, level + 1);
  out.push_back('}');
  append_newline_indent(out, level);
  out.push_back('}');
}

void append_extra_scene_json(std::string& out, const ExtraSceneMetrics& m, int level) {
  out.push_back('{');
  append_extra_key(out, "label_metrics", level + 1, true);
  append_label_metrics(out, m.classes, level + 1);
  append_means(out, m.hota_mean, m.identity_mean, level + 1);
  append_newline_indent(out, level);
  out.push_back('}');
}

std::string format_extra_metrics_table(const ExtraMetrics& m) {
  std::string out =
      "\nExtra metrics (TrackEval HOTA over alpha 0.05-0.95, Identity at 0.5; at each class's best-MOTA "
      "threshold):\n\t\t";
  for (std::size_t k = 0; k < kExtraMetricNames.size(); ++k) {
    if (k) out.push_back('\t');
    for (const char ch : kExtraMetricNames[k]) out.push_back(static_cast<char>(std::toupper(ch)));
  }
  out.push_back('\n');
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    const auto& e = m.classes[c];
    out.append(row(std::string(kClassNames[c].substr(0, 7)), e.hota, e.identity, e.evaluated))
        .push_back('\n');
  }
  out.append(row("mean", m.hota_mean, m.identity_mean, true)).push_back('\n');
  if (!m.scenes.empty()) {
    out.append("\nPer scene (class means):\n");
    for (const auto& s : m.scenes)
      out.append(row(s.name, s.hota_mean, s.identity_mean, true)).push_back('\n');
  }
  return out;
}

}  // namespace scoretrack::eval
