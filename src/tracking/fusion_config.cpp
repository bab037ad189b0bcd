#include "scoretrack/tracking/fusion_config.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"

namespace scoretrack::tracking {
namespace {

[[noreturn]] void bad(const std::string& source, std::string_view key, const std::string& what) {
  throw ConfigError(concat(source, ": \"fusion.", excerpt(key), "\": ", what));
}

double number(const nlohmann::json& j, const std::string& source, std::string_view key) {
  if (!j.is_number()) bad(source, key, "expected a number");
  return j.get<double>();
}

std::string text(const nlohmann::json& j, const std::string& source, std::string_view key) {
  if (!j.is_string()) bad(source, key, "expected a string");
  return j.get<std::string>();
}

PairMatching matching(const nlohmann::json& j, const std::string& source, std::string_view key) {
  const auto s = text(j, source, key);
  if (s == "greedy") return PairMatching::greedy;
  if (s == "hungarian") return PairMatching::hungarian;
  bad(source, key, "expected \"greedy\" or \"hungarian\"");
}

void gates(const nlohmann::json& j, std::array<double, kNumDetectionClasses>& out, const std::string& source,
           std::string_view key) {
  if (!j.is_object()) bad(source, key, "expected an object {class: metres}");
  for (const auto& [cls, d] : j.items()) {
    const auto c = parse_class(cls);
    if (!c) bad(source, key, "unknown class \"" + excerpt(cls) + "\"");
    out[class_index(*c)] = number(d, source, concat(key, ".", cls));
  }
}

nlohmann::json gates_json(const std::array<double, kNumDetectionClasses>& g) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < kNumDetectionClasses; ++i) j[std::string(kClassNames[i])] = g[i];
  return j;
}

const char* matching_name(PairMatching m) {
  return m == PairMatching::greedy ? "greedy" : "hungarian";
}

}  // namespace

std::string_view method_name(FusionMethodKind m) {
  switch (m) {
    case FusionMethodKind::cbmot:
      return "cbmot";
    case FusionMethodKind::union_max:
      return "union-max";
    case FusionMethodKind::intersection:
      return "intersection";
  }
  return "";
}

FusionConfig cbmot_fusion_preset() {
  FusionConfig c;
  c.star = true;
  return c;
}

FusionConfig apply_fusion_json(FusionConfig c, const nlohmann::json& j, const std::string& source) {
  if (!j.is_object()) throw ConfigError(source + ": \"fusion\": expected an object {parameter: value}");
  for (const auto& [key, v] : j.items()) {
    if (key == "method") {
      const auto s = text(v, source, key);
      if (s == "cbmot")
        c.method = FusionMethodKind::cbmot;
      else if (s == "union-max")
        c.method = FusionMethodKind::union_max;
      else if (s == "intersection")
        c.method = FusionMethodKind::intersection;
      else
        bad(source, key, "expected \"cbmot\", \"union-max\" or \"intersection\"");
    } else if (key == "association") {
      c.matching = matching(v, source, key);
    } else if (key == "decay1") {
      c.decay1 = number(v, source, key);
    } else if (key == "decay2") {
      c.decay2 = number(v, source, key);
    } else if (key == "star") {
      if (!v.is_boolean()) bad(source, key, "expected true or false");
      c.star = v.get<bool>();
    } else if (key == "deletion_threshold") {
      c.deletion_threshold = number(v, source, key);
    } else if (key == "v_min") {
      c.v_min = number(v, source, key);
    } else if (key == "v_max") {
      c.v_max = number(v, source, key);
    } else if (key == "v_weight") {
      c.v_weight = number(v, source, key);
    } else if (key == "max_distance") {
      gates(v, c.max_distance, source, key);
    } else if (key == "relink") {
      if (v.is_null()) {  // --relink none reaches here as null through set_parameter
        c.relink = Relinking::none;
        continue;
      }
      const auto s = text(v, source, key);
      if (s == "cbmot")
        c.relink = Relinking::cbmot;
      else if (s == "none")
        c.relink = Relinking::none;
      else
        bad(source, key, "expected \"cbmot\" or \"none\"");
    } else if (key == "relink_association") {
      c.relink_matching = matching(v, source, key);
    } else if (key == "relink_max_distance") {
      gates(v, c.relink_max_distance, source, key);
    } else {
      bad(source, key, "unknown parameter");
    }
  }
  validate(c);
  return c;
}

nlohmann::json to_json(const FusionConfig& c) {
  nlohmann::json j;
  j["method"] = std::string(method_name(c.method));
  j["association"] = matching_name(c.matching);
  j["decay1"] = c.decay1;
  j["decay2"] = c.decay2;
  j["star"] = c.star;
  j["deletion_threshold"] = c.deletion_threshold;
  j["v_min"] = c.v_min;
  j["v_max"] = c.v_max;
  j["v_weight"] = c.v_weight;
  j["max_distance"] = gates_json(c.max_distance);
  j["relink"] = c.relink == Relinking::cbmot ? "cbmot" : "none";
  j["relink_association"] = matching_name(c.relink_matching);
  j["relink_max_distance"] = gates_json(c.relink_max_distance);
  return j;
}

void validate(const FusionConfig& c) {
  auto fail = [](const std::string& what) { throw ConfigError("invalid fusion config: " + what); };
  for (const double* x : {&c.decay1, &c.decay2, &c.deletion_threshold, &c.v_min, &c.v_max, &c.v_weight}) {
    if (!std::isfinite(*x)) fail("decays, thresholds and velocity factors must be finite numbers");
  }
  if (c.decay1 < 0 || c.decay1 > 1 || c.decay2 < 0 || c.decay2 > 1)
    fail("decay1 and decay2 must be in [0, 1]");
  if (!(c.v_min > 0) || !(c.v_max > 0)) fail("v_min and v_max must be > 0");
  for (std::size_t i = 0; i < kNumDetectionClasses; ++i) {
    if (!(c.max_distance[i] >= 0) || !std::isfinite(c.max_distance[i]) || !(c.relink_max_distance[i] >= 0) ||
        !std::isfinite(c.relink_max_distance[i]))
      fail("gates of " + std::string(kClassNames[i]) + " must be finite numbers >= 0");
  }
}

}  // namespace scoretrack::tracking
