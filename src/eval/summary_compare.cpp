#include "scoretrack/eval/summary_compare.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/core/nan.hpp"
#include "scoretrack/eval/eval_config.hpp"
#include "scoretrack/eval/extra_metrics_output.hpp"
#include "scoretrack/io/json_parse.hpp"

namespace scoretrack::eval {
namespace {

[[noreturn]] void bad(const std::filesystem::path& file, const std::string& place, const std::string& what) {
  throw ConfigError(file.string() + (place.empty() ? "" : ": " + place) + ": " + what);
}

// The devkit writes Python's bare NaN / Infinity tokens, which are not JSON: NaN becomes null here and
// the infinities strings that number() reads back as infinities (JSON numbers have no infinity).
constexpr const char* kPlusInf = "\"\\u0001inf\"";
constexpr const char* kMinusInf = "\"\\u0001-inf\"";

std::string python_tokens_to_json(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      out.push_back(c);
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
      out.push_back(c);
    } else if (text.compare(i, 3, "NaN") == 0) {
      out.append("null");
      i += 2;
    } else if (text.compare(i, 9, "-Infinity") == 0) {
      out.append(kMinusInf);
      i += 8;
    } else if (text.compare(i, 8, "Infinity") == 0) {
      out.append(kPlusInf);
      i += 7;
    } else {
      out.push_back(c);
    }
  }
  return out;
}

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) bad(path, "", "cannot be read");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return io::parse_json(python_tokens_to_json(ss.str()), path.string(), io::JsonKind::input);
  } catch (const nlohmann::json::exception& e) {
    bad(path, "", std::string("malformed JSON: ") + e.what());
  }
}

double number(const nlohmann::json& v, const std::filesystem::path& file, const std::string& place) {
  if (v.is_null()) return kNaN;
  if (v.is_string() && v.get_ref<const std::string&>() == "\x01inf")
    return std::numeric_limits<double>::infinity();
  if (v.is_string() && v.get_ref<const std::string&>() == "\x01-inf")
    return -std::numeric_limits<double>::infinity();
  if (!v.is_number()) bad(file, place, "expected a number");
  return v.get<double>();
}

bool is_metric(const std::string& name) {
  for (const auto m : kMetricNames)
    if (m == name) return true;
  for (const auto m : kExtraMetricNames)
    if (m == name) return true;
  return false;
}

// The 17 aggregated metrics and, from "extra_metrics", the 14 class means of an object.
void read_means(const nlohmann::json& obj, std::map<std::string, double>& into,
                const std::filesystem::path& file, const std::string& where) {
  for (const auto m : kMetricNames) {
    const std::string name(m);
    if (!obj.contains(name)) bad(file, where, "missing key '" + name + "'");
    into[name] = number(obj[name], file, where + name);
  }
  if (obj.contains("extra_metrics")) {
    const auto& e = obj["extra_metrics"];
    for (const auto m : kExtraMetricNames) {
      const std::string name(m);
      if (e.contains(name)) into[name] = number(e[name], file, where + "extra_metrics." + name);
    }
  }
}

void read_label_metrics(const nlohmann::json& lm, std::map<std::string, std::map<std::string, double>>& into,
                        const std::filesystem::path& file, const std::string& where) {
  if (!lm.is_object()) bad(file, where, "expected an object");
  for (const auto& [metric, classes] : lm.items()) {
    if (!classes.is_object()) bad(file, where + metric, "expected an object of classes");
    for (const auto& [cls, v] : classes.items())
      into[cls][metric] = number(v, file, where + metric + "." + cls);
  }
}

std::string fmt(double v) {
  char buf[32];
  if (std::isnan(v))
    std::snprintf(buf, sizeof buf, "nan");
  else if (std::isinf(v))
    std::snprintf(buf, sizeof buf, v > 0 ? "inf" : "-inf");
  else if (std::fabs(v) >= 1000 || v == std::trunc(v))
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else
    std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

// "better", "worse" or "same" for a change of `metric` from base to fresh.
std::string verdict(const std::string& metric, double fresh, double base) {
  if (std::isnan(fresh) && std::isnan(base)) return "";
  if (std::isnan(fresh) || std::isnan(base)) return "n/a";
  const int dir = metric_direction(metric);
  if (fresh == base || dir == 0) return fresh == base ? "" : "changed";
  return (fresh - base) * dir > 0 ? "better" : "worse";
}

void append_row(std::string& out, const std::string& label, const std::string& metric, double fresh,
                double base, const std::string& extra) {
  char buf[256];
  const double delta = fresh - base;
  const std::string d = std::isnan(delta) ? "" : (delta > 0 ? "+" : "") + fmt(delta);
  std::snprintf(buf, sizeof buf, "  %-22s %-7s %12s %12s %12s  %s%s\n", label.c_str(), metric.c_str(),
                fmt(fresh).c_str(), fmt(base).c_str(), d.c_str(), verdict(metric, fresh, base).c_str(),
                extra.c_str());
  out.append(buf);
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out.append("&amp;");
        break;
      case '<':
        out.append("&lt;");
        break;
      case '>':
        out.append("&gt;");
        break;
      case '"':
        out.append("&quot;");
        break;
      default:
        out.push_back(c);
    }
  }
  return out;
}

}  // namespace

std::filesystem::path summary_file(const std::filesystem::path& given) {
  std::error_code ec;
  if (!std::filesystem::is_directory(given, ec)) return given;
  const auto inside = given / "metrics_summary.json";
  if (!std::filesystem::exists(inside, ec))
    bad(given, "", "a folder without metrics_summary.json (not an eval --output-dir)");
  return inside;
}

SummaryFigures read_summary_figures(const std::filesystem::path& given) {
  const std::filesystem::path summary = summary_file(given);
  SummaryFigures f;
  const nlohmann::json j = read_json(summary);
  if (!j.is_object()) bad(summary, "", "expected a metrics_summary.json object");
  if (!j.contains("label_metrics"))
    bad(summary, "", "missing key 'label_metrics' (not a metrics_summary.json)");
  read_means(j, f.overall, summary, "");
  read_label_metrics(j["label_metrics"], f.per_class, summary, "label_metrics.");
  if (j.contains("extra_metrics") && j["extra_metrics"].contains("label_metrics"))
    read_label_metrics(j["extra_metrics"]["label_metrics"], f.per_class, summary,
                       "extra_metrics.label_metrics.");
  const auto scenes_path = summary.parent_path() / "metrics_per_scene.json";
  if (std::filesystem::is_regular_file(scenes_path)) {
    const nlohmann::json s = read_json(scenes_path);
    if (!s.is_object()) bad(scenes_path, "", "expected an object of scenes");
    for (const auto& [scene, obj] : s.items()) read_means(obj, f.per_scene[scene], scenes_path, scene + ".");
  }
  return f;
}

int metric_direction(const std::string& m) {
  static const std::set<std::string> lower = {"amotp", "motp", "ml",  "faf", "fp",   "fn",
                                              "ids",   "frag", "tid", "lgd", "idfp", "idfn"};
  if (m == "gt") return 0;
  return lower.count(m) ? -1 : 1;
}

std::vector<Tolerance> parse_tolerances(const std::string& text) {
  std::vector<Tolerance> out;
  std::set<std::string> given;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t comma = text.find(',', start);
    if (comma == std::string::npos) comma = text.size();
    const std::string item = text.substr(start, comma - start);
    start = comma + 1;
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw ConfigError("--tolerance: expected METRIC=VALUE[%], got " + in_quotes(item));
    Tolerance t;
    t.metric = item.substr(0, eq);
    std::string value = item.substr(eq + 1);
    if (!is_metric(t.metric)) throw ConfigError("--tolerance: unknown metric " + in_quotes(t.metric));
    if (!given.insert(t.metric).second)  // one of the two would silently win
      throw ConfigError("--tolerance: metric " + in_quotes(t.metric) + " is given twice");
    if (!value.empty() && value.back() == '%') {
      t.relative = true;
      value.pop_back();
    }
    std::size_t used = 0;
    try {
      t.value = std::stod(value, &used);
    } catch (const std::exception&) {
      used = std::string::npos;
    }
    if (used != value.size() || !(t.value >= 0) || !std::isfinite(t.value))
      throw ConfigError("--tolerance: " + in_quotes(item) + " needs a non-negative number");
    out.push_back(t);
  }
  if (out.empty()) throw ConfigError("--tolerance: no metric given");
  return out;
}

std::vector<Check> check_tolerances(const SummaryFigures& fresh, const SummaryFigures& baseline,
                                    const std::vector<Tolerance>& tolerances, bool allow_nan) {
  std::vector<Check> out;
  for (const Tolerance& t : tolerances) {
    const auto fi = fresh.overall.find(t.metric), bi = baseline.overall.find(t.metric);
    if (fi == fresh.overall.end() || bi == baseline.overall.end())
      throw ConfigError("--tolerance: '" + t.metric +
                        "' is not in both summaries (extra metrics need eval "
                        "--extra-metrics on both)");
    Check c;
    c.metric = t.metric;
    c.new_value = fi->second;
    c.baseline = bi->second;
    // A relative slack of an infinite baseline would be infinite too and pass anything.
    c.allowed = !t.relative ? t.value : std::isfinite(c.baseline) ? std::fabs(c.baseline) * t.value / 100 : 0;
    const int dir = metric_direction(t.metric);
    char buf[256];
    if (std::isnan(c.baseline) || std::isnan(c.new_value)) {
      // A NaN baseline would disable the check: it fails like a NaN in the new run, unless allowed.
      // (Only NaN: an infinity is a number, compared below; -inf AMOTA is infinitely worse.)
      c.passed = allow_nan;
      std::snprintf(buf, sizeof buf, "%s: %s against baseline %s (NaN %s)", t.metric.c_str(),
                    fmt(c.new_value).c_str(), fmt(c.baseline).c_str(),
                    allow_nan ? "allowed by --allow-nan" : "fails the check; --allow-nan accepts it");
    } else {
      // dir 0 (gt): any change beyond the slack fails.
      // Equal values first: inf - inf is NaN, and two equal infinities are no change.
      const double worse_by = c.new_value == c.baseline ? 0.0
                              : dir == 0                ? std::fabs(c.new_value - c.baseline)
                                                        : (c.baseline - c.new_value) * dir;
      c.passed = !(worse_by > c.allowed);
      std::snprintf(buf, sizeof buf, "%s: %s against baseline %s (%s by %s, tolerance %s)", t.metric.c_str(),
                    fmt(c.new_value).c_str(), fmt(c.baseline).c_str(), worse_by > 0 ? "worse" : "not worse",
                    fmt(std::max(0.0, worse_by)).c_str(), fmt(c.allowed).c_str());
    }
    c.message = buf;
    out.push_back(c);
  }
  return out;
}

std::string format_comparison(const SummaryFigures& fresh, const SummaryFigures& baseline,
                              const std::vector<Check>& checks) {
  std::string out;
  char head[256];
  std::snprintf(head, sizeof head, "  %-22s %-7s %12s %12s %12s\n", "", "metric", "new", "baseline", "delta");
  out.append("Overall:\n").append(head);
  // In the devkit's order (its table and metrics_summary.json), then the extra metrics in theirs.
  std::vector<std::string> order(kMetricNames.begin(), kMetricNames.end());
  order.insert(order.end(), kExtraMetricNames.begin(), kExtraMetricNames.end());
  for (const std::string& metric : order) {
    const auto fi = fresh.overall.find(metric);
    const auto it = baseline.overall.find(metric);
    if (fi == fresh.overall.end() || it == baseline.overall.end()) continue;
    std::string extra;
    for (const Check& c : checks)
      if (c.metric == metric) extra = c.passed ? "  [ok]" : "  [FAIL: tolerance " + fmt(c.allowed) + "]";
    append_row(out, "all", metric, fi->second, it->second, extra);
  }
  // Per class and per scene: the checked metrics (or AMOTA and MOTA when none).
  std::vector<std::string> shown;
  for (const Check& c : checks) shown.push_back(c.metric);
  if (shown.empty()) shown = {"amota", "mota"};
  const auto section = [&](const char* title, const auto& a, const auto& b) {
    bool any = false;
    for (const auto& [name, metrics] : a) {
      const auto bi = b.find(name);
      if (bi == b.end()) continue;
      if (!any) out.append(title).append(head);
      any = true;
      for (const std::string& m : shown) {
        const auto x = metrics.find(m), y = bi->second.find(m);
        if (x == metrics.end() || y == bi->second.end()) continue;
        append_row(out, name, m, x->second, y->second, "");
      }
    }
  };
  section("Per class:\n", fresh.per_class, baseline.per_class);
  section("Per scene (class means):\n", fresh.per_scene, baseline.per_scene);
  std::size_t failed = 0;
  for (const Check& c : checks) failed += c.passed ? 0 : 1;
  char tail[128];
  std::snprintf(tail, sizeof tail, "%zu of %zu checked metrics within tolerance\n", checks.size() - failed,
                checks.size());
  out.append(tail);
  return out;
}

std::string junit_xml(const std::vector<Check>& checks, const std::string& new_name,
                      const std::string& baseline_name) {
  std::size_t failed = 0;
  for (const Check& c : checks) failed += c.passed ? 0 : 1;
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<testsuites tests=\"" + std::to_string(checks.size()) + "\" failures=\"" + std::to_string(failed) +
         "\">\n";
  out += "  <testsuite name=\"scoretrack compare\" tests=\"" + std::to_string(checks.size()) +
         "\" failures=\"" + std::to_string(failed) + "\" errors=\"0\">\n";
  out += "    <properties>\n      <property name=\"new\" value=\"" + xml_escape(new_name) +
         "\"/>\n      <property name=\"baseline\" value=\"" + xml_escape(baseline_name) +
         "\"/>\n    </properties>\n";
  for (const Check& c : checks) {
    out += "    <testcase classname=\"scoretrack.compare\" name=\"" + xml_escape(c.metric) + "\"";
    if (c.passed) {
      out += "><system-out>" + xml_escape(c.message) + "</system-out></testcase>\n";
    } else {
      out += ">\n      <failure message=\"" + xml_escape(c.message) +
             "\" type=\"regression\"/>\n    </testcase>\n";
    }
  }
  out += "  </testsuite>\n</testsuites>\n";
  return out;
}

}  // namespace scoretrack::eval
