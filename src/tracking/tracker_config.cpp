#include "scoretrack/tracking/tracker_config.hpp"

#include <spdlog/spdlog.h>
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/core/input_file.hpp"
#include "scoretrack/core/presets.hpp"
#include "scoretrack/io/json_parse.hpp"

namespace scoretrack::tracking {
namespace {

constexpr std::array<double, kNumDetectionClasses> kCenterPointGates{3, 5.5, 4, 13, 1, 3, 4, 1, 1, 1};
constexpr std::array<double, kNumDetectionClasses> kCbmotGates{2.5, 5.5, 3, 4, 1, 2, 4, 1, 1, 1};

[[noreturn]] void bad(const std::string& source, std::string_view key, const std::string& what) {
  throw ConfigError(source + ": \"" + excerpt(key) + "\": " + what);
}

ObjectClass class_or_throw(std::string_view name, const std::string& source, std::string_view key) {
  const auto c = parse_class(name);
  if (!c) bad(source, key, "unknown class \"" + excerpt(name) + "\"");
  return *c;
}

ClassSet class_set(const nlohmann::json& j, const std::string& source, std::string_view key) {
  if (!j.is_array()) bad(source, key, "expected an array of class names");
  ClassSet set;
  for (const auto& e : j) {
    if (!e.is_string()) bad(source, key, "expected class names");
    set.insert(class_or_throw(e.get<std::string>(), source, key));
  }
  return set;
}

nlohmann::json class_list(ClassSet set) {
  auto a = nlohmann::json::array();
  for (std::size_t i = 0; i < kNumDetectionClasses; ++i) {
    if (set.contains(static_cast<ObjectClass>(i))) a.push_back(kClassNames[i]);
  }
  return a;
}

double number(const nlohmann::json& j, const std::string& source, std::string_view key) {
  if (!j.is_number()) bad(source, key, "expected a number");
  return j.get<double>();
}

int integer(const nlohmann::json& j, const std::string& source, std::string_view key) {
  if (j.is_number_float()) {
    // 40.0 and 4E1 are the integer 40 in JSON's number model (a script computing max_age as a float).
    const double d = j.get<double>();
    if (!(std::trunc(d) == d)) bad(source, key, "expected an integer, got " + j.dump());
    if (d > std::numeric_limits<int>::max() || d < std::numeric_limits<int>::min())
      bad(source, key, "integer out of range");
    return static_cast<int>(d);
  }
  if (!j.is_number_integer()) bad(source, key, "expected an integer");
  // get<int> would wrap a larger value silently (4294967299 -> 3).
  if (j.is_number_unsigned() ? j.get<std::uint64_t>() > std::numeric_limits<int>::max()
                             : (j.get<std::int64_t>() > std::numeric_limits<int>::max() ||
                                j.get<std::int64_t>() < std::numeric_limits<int>::min())) {
    bad(source, key, "integer out of range");
  }
  return j.get<int>();
}

std::optional<double> threshold(const nlohmann::json& j, const std::string& source, std::string_view key) {
  if (j.is_null()) return std::nullopt;
  return number(j, source, key);
}

// Keys that hold for the whole output and so never differ per class.
constexpr std::array<const char*, 4> kWholeOutputKeys = {"tracked_classes", "output_classes",
                                                         "max_boxes_per_sample", "fusion"};

bool is_whole_output_key(std::string_view key) {
  return std::find(kWholeOutputKeys.begin(), kWholeOutputKeys.end(), key) != kWholeOutputKeys.end();
}

std::string text(const nlohmann::json& j, const std::string& source, std::string_view key) {
  if (!j.is_string()) bad(source, key, "expected a string");
  return j.get<std::string>();
}

// Whether validate also checks the keys a config's lifecycle makes moot. set_parameter leaves that to
// the caller's validate after its last parameter: flags and grid values are applied one by one, and
// `--lifecycle count --decay 0` over a score config passes through count with its decay in between.
enum class Checks { all, values };

void check(const TrackerConfig& c, Checks checks);

TrackerConfig apply_json(TrackerConfig c, const nlohmann::json& j, const std::string& source, Checks checks);

std::string number_text(double v) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::to_string(v);
}

// decay, score_update and score_model act in the score lifecycle only, and score_model with score_update
// learned only: elsewhere a value other than the default would be accepted and ignored. "" when `c` has
// none.
std::string moot_lifecycle_key(const TrackerConfig& c) {
  if (c.lifecycle != Lifecycle::count) {
    // The same for a model beside another update: only score_update learned reads it.
    if (c.score_model.empty() || c.score_update == ScoreUpdate::learned) return {};
    return "score_model " + excerpt(c.score_model) +
           " is read by score_update learned only (score_update is " +
           std::string(score_update_name(c.score_update)) + ")";
  }
  std::string what;
  if (c.decay != 0.0)
    what = "decay " + number_text(c.decay);
  else if (c.score_update != ScoreUpdate::multiplication)
    what = "score_update " + std::string(score_update_name(c.score_update));
  else if (!c.score_model.empty())
    what = "score_model " + excerpt(c.score_model);
  else
    return {};
  return what + " applies to the score lifecycle only (lifecycle is count)";
}

}  // namespace

std::optional<TrackerConfig> preset(std::string_view name) {
  TrackerConfig c;
  if (name == "centerpoint") {
    // CenterPoint's pub_test.py: 7 classes, its gate table, max_age 3, every match and newborn written.
    c.tracked_classes = ClassSet::tracking();
    c.max_distance = kCenterPointGates;
    c.backprojection = Backprojection::centerpoint;
    c.lifecycle = Lifecycle::count;
    c.max_age = 3;
    c.min_hits = 1;
    return c;
  }
  if (name == "cbmot-learned-fusion") {
    // CBMOT's Results.sh line 5: the learned score update (--score_update nn), decay 0, max_age 6, then
    // the fusion as in line 4. The model is a parameter: score_model FILE (--score-model).
    c = *preset("cbmot-fusion");
    c.score_update = ScoreUpdate::learned;
    c.decay = 0.0;
    c.max_age = 6;
    return c;
  }
  if (name == "cbmot-fusion") {
    // CBMOT's Results.sh line 4: line 3's tracker, then the fusion with the camera tracklets (--star True).
    c = *preset("cbmot-score");
    c.fusion = tracking::cbmot_fusion_preset();
    return c;
  }
  if (name == "cbmot-count" || name == "cbmot-score") {
    // CBMOT's Results.sh lines 1 and 3: all 10 classes tracked, 7 written, its tuned gate table.
    c.tracked_classes = ClassSet::all();
    c.max_distance = kCbmotGates;
    c.backprojection = Backprojection::cbmot;
    c.min_hits = 1;
    c.activation_threshold = 1.0;
    c.deletion_threshold = 0.0;
    c.detection_threshold = 0.0;
    if (name == "cbmot-count") {
      c.lifecycle = Lifecycle::count;
      c.decay = 0.0;
      c.max_age = 3;
    } else {
      c.lifecycle = Lifecycle::score;
      c.score_update = ScoreUpdate::multiplication;
      c.decay = 0.2;
      c.max_age = 40;
    }
    return c;
  }
  // Any other shipped tracker preset ("preset": "scoretrack").
  if (const Preset* p = find_preset(name, PresetKind::tracker))
    return parse_config_text(p->text, "preset " + std::string(p->name));
  return std::nullopt;
}

TrackerConfig apply_config_json(TrackerConfig c, const nlohmann::json& j, const std::string& source) {
  return apply_json(std::move(c), j, source, Checks::all);
}

namespace {

TrackerConfig apply_json(TrackerConfig c, const nlohmann::json& j, const std::string& source, Checks checks) {
  if (!j.is_object()) throw ConfigError(source + ": a tracker config must be a JSON object");
  if (const auto p = j.find("preset"); p != j.end()) {
    const auto base = preset(text(*p, source, "preset"));
    if (!base) {
      bad(source, "preset",
          "unknown preset \"" + excerpt(p->get<std::string>()) +
              "\" (known: " + preset_names(PresetKind::tracker) + ")");
    }
    c = *base;
  }
  const nlohmann::json* per_class = nullptr;
  for (const auto& [key, v] : j.items()) {
    if (key == "preset" || key == "description") continue;
    if (key == "tuned") {  // how `scoretrack tune` made the config: a record, no parameter
      if (!v.is_object()) bad(source, key, "expected an object (the record scoretrack tune writes)");
      continue;
    }
    if (key == "per_class") {
      if (!v.is_object()) bad(source, key, "expected an object {class: {parameter: value}}");
      per_class = &v;
    } else if (key == "tracker") {
      const auto s = text(v, source, key);
      if (s == "point")
        c.tracker = TrackerKind::point;
      else if (s == "kalman")
        c.tracker = TrackerKind::kalman;
      else
        bad(source, key, "expected \"point\" or \"kalman\"");
    } else if (key == "kalman") {
      c.kalman = kalman::apply_kalman_json(std::move(c.kalman), v, source);
    } else if (key == "tracked_classes") {
      c.tracked_classes = class_set(v, source, key);
    } else if (key == "output_classes") {
      c.output_classes = class_set(v, source, key);
    } else if (key == "max_distance") {
      if (!v.is_object()) bad(source, key, "expected an object {class: metres}");
      for (const auto& [cls, d] : v.items()) {
        c.max_distance[class_index(class_or_throw(cls, source, key))] =
            number(d, source, "max_distance." + cls);
      }
    } else if (key == "association") {
      const auto s = text(v, source, key);
      if (s == "greedy")
        c.association = AssociationMethod::greedy;
      else if (s == "hungarian")
        c.association = AssociationMethod::hungarian;
      else
        bad(source, key, "expected \"greedy\" or \"hungarian\"");
    } else if (key == "sort_by_score") {
      if (!v.is_boolean()) bad(source, key, "expected true or false");
      c.sort_by_score = v.get<bool>();
    } else if (key == "backprojection") {
      const auto s = text(v, source, key);
      if (s == "centerpoint")
        c.backprojection = Backprojection::centerpoint;
      else if (s == "cbmot")
        c.backprojection = Backprojection::cbmot;
      else
        bad(source, key, "expected \"centerpoint\" or \"cbmot\"");
    } else if (key == "lifecycle") {
      const auto s = text(v, source, key);
      if (s == "count")
        c.lifecycle = Lifecycle::count;
      else if (s == "score")
        c.lifecycle = Lifecycle::score;
      else
        bad(source, key, "expected \"count\" or \"score\"");
    } else if (key == "score_update") {
      const auto f = parse_score_update(text(v, source, key));
      if (!f) bad(source, key, "expected mul, parallel, add, max or learned");
      c.score_update = *f;
    } else if (key == "score_model") {
      if (v.is_null()) {
        c.score_model.clear();
        c.score_network.reset();
      } else {
        c.score_model = text(v, source, key);
        if (c.score_model.empty()) bad(source, key, "expected the path of a score model file");
        c.score_network = std::make_shared<const ScoreModel>(ScoreModel::load(c.score_model));
      }
    } else if (key == "decay") {
      c.decay = number(v, source, key);
    } else if (key == "max_age") {
      c.max_age = integer(v, source, key);
    } else if (key == "min_hits") {
      c.min_hits = integer(v, source, key);
    } else if (key == "activation_threshold") {
      c.activation_threshold = threshold(v, source, key);
    } else if (key == "deletion_threshold") {
      c.deletion_threshold = threshold(v, source, key);
    } else if (key == "detection_threshold") {
      c.detection_threshold = threshold(v, source, key);
    } else if (key == "max_boxes_per_sample") {
      c.max_boxes_per_sample = integer(v, source, key);
    } else if (key == "fusion") {
      if (v.is_null())
        c.fusion.reset();
      else
        c.fusion = tracking::apply_fusion_json(c.fusion.value_or(tracking::FusionConfig{}), v, source);
    } else {
      bad(source, key, "unknown parameter");
    }
  }
  // Keys of `j` changed the shared parameters; classes with an entry of their own keep it on top.
  std::vector<ClassTrackerConfig> entries;
  if (per_class) {
    TrackerConfig shared = c;
    shared.per_class.clear();
    for (const auto& [name, overrides] : per_class->items()) {
      const std::string place = "per_class." + name;
      const auto cls = class_or_throw(name, source, "per_class");
      if (!overrides.is_object()) bad(source, place, "expected an object {parameter: value}");
      for (const auto& [k, unused] : overrides.items()) {
        if (k == "preset" || k == "per_class" || is_whole_output_key(k))
          bad(source, place + "." + k, "cannot differ per class");
      }
      // The lifecycle keys of an entry are checked with the whole config below, naming the entry.
      entries.push_back(
          {cls, class_only(apply_json(shared, overrides, source + " " + place, Checks::values), cls)});
    }
  } else {
    // Shared keys set later (flags, grids) apply to every class's own tracker too.
    nlohmann::json shared_keys = j;
    shared_keys.erase("preset");
    shared_keys.erase("description");
    shared_keys.erase("tuned");
    for (const char* k : kWholeOutputKeys) shared_keys.erase(k);
    for (auto& e : c.per_class) {
      if (!shared_keys.empty())
        e.config = class_only(apply_json(e.config, shared_keys, source, Checks::values), e.cls);
    }
    entries = std::move(c.per_class);
  }
  c.per_class = std::move(entries);
  try {
    check(c, checks);
  } catch (const ConfigError& e) {
    throw ConfigError(source + ": " + e.what());  // the file (or parameter) that made it invalid
  }
  return c;
}

}  // namespace

TrackerConfig class_only(TrackerConfig config, ObjectClass cls) {
  config.per_class.clear();
  config.tracked_classes = ClassSet{};
  config.tracked_classes.insert(cls);
  config.output_classes = config.tracked_classes;
  return config;
}

std::vector<TrackerConfig> split_by_class(const TrackerConfig& config) {
  std::vector<TrackerConfig> out;
  TrackerConfig shared = config;
  shared.per_class.clear();
  for (const auto& e : config.per_class) {
    ClassSet tracked, written;
    for (std::size_t i = 0; i < kNumDetectionClasses; ++i) {
      const auto cls = static_cast<ObjectClass>(i);
      if (cls == e.cls) continue;
      if (shared.tracked_classes.contains(cls)) tracked.insert(cls);
      if (shared.output_classes.contains(cls)) written.insert(cls);
    }
    shared.tracked_classes = tracked;
    shared.output_classes = written;
  }
  // A shared tracker that writes nothing cannot change any output: it is not run.
  if (config.per_class.empty() || (!shared.tracked_classes.empty() && !shared.output_classes.empty()))
    out.push_back(shared);
  for (const auto& e : config.per_class) out.push_back(e.config);
  return out;
}

TrackerConfig parse_config_text(std::string_view text, const std::string& source, TrackerConfig base) {
  nlohmann::json j;
  try {
    j = io::parse_json(text, source, io::JsonKind::config);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(source + ": malformed JSON at byte " + std::to_string(e.byte));
  } catch (const nlohmann::json::exception&) {  // out_of_range: a number beyond double's range
    throw ConfigError(source + ": a number is out of range");
  }
  return apply_config_json(std::move(base), j, source);
}

TrackerConfig load_config_file(const std::string& path, TrackerConfig base) {
  return parse_config_text(read_input_file(path, InputFileKind::config), path, std::move(base));
}

nlohmann::json to_json(const TrackerConfig& c) {
  nlohmann::json j;
  j["tracked_classes"] = class_list(c.tracked_classes);
  j["output_classes"] = class_list(c.output_classes);
  nlohmann::json gates = nlohmann::json::object();
  for (std::size_t i = 0; i < kNumDetectionClasses; ++i) {
    if (c.tracked_classes.contains(static_cast<ObjectClass>(i)))
      gates[std::string(kClassNames[i])] = c.max_distance[i];
  }
  j["max_distance"] = gates;
  j["association"] = c.association == AssociationMethod::greedy ? "greedy" : "hungarian";
  j["sort_by_score"] = c.sort_by_score;
  j["backprojection"] = c.backprojection == Backprojection::centerpoint ? "centerpoint" : "cbmot";
  j["lifecycle"] = c.lifecycle == Lifecycle::count ? "count" : "score";
  j["score_update"] = std::string(score_update_name(c.score_update));
  if (!c.score_model.empty()) j["score_model"] = c.score_model;  // absent from the closed-form configs
  j["decay"] = c.decay;
  j["max_age"] = c.max_age;
  j["min_hits"] = c.min_hits;
  auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  j["activation_threshold"] = opt(c.activation_threshold);
  j["deletion_threshold"] = opt(c.deletion_threshold);
  j["detection_threshold"] = opt(c.detection_threshold);
  j["max_boxes_per_sample"] = c.max_boxes_per_sample;
  // The point tracker's configs print as they always have; the Kalman keys appear when any tracker uses them.
  const bool kalman = c.tracker == TrackerKind::kalman ||
                      std::any_of(c.per_class.begin(), c.per_class.end(), [](const ClassTrackerConfig& e) {
                        return e.config.tracker == TrackerKind::kalman;
                      });
  if (kalman) {
    j["tracker"] = c.tracker == TrackerKind::kalman ? "kalman" : "point";
    j["kalman"] = kalman::to_json(c.kalman, c.tracked_classes);
  }
  if (c.fusion) j["fusion"] = tracking::to_json(*c.fusion);
  if (!c.per_class.empty()) {
    nlohmann::json per_class = nlohmann::json::object();
    for (const auto& e : c.per_class) {
      // Only what differs from the shared parameters.
      const nlohmann::json own = to_json(e.config);
      nlohmann::json diff = nlohmann::json::object();
      for (const auto& [key, value] : own.items()) {
        if (is_whole_output_key(key)) continue;
        if (key == "max_distance") {
          const double d = e.config.max_distance[class_index(e.cls)];
          if (d != c.max_distance[class_index(e.cls)])
            diff["max_distance"][std::string(class_name(e.cls))] = d;
        } else if (value != j[key]) {
          diff[key] = value;
        }
      }
      per_class[std::string(class_name(e.cls))] = diff;
    }
    j["per_class"] = per_class;
  }
  return j;
}

void set_parameter(TrackerConfig& c, std::string_view name, std::string_view value) {
  // Route through the JSON path so flags, grids and files share one set of checks.
  nlohmann::json v;
  const std::string s(value);
  double d = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), d);
  const bool is_number = ec == std::errc() && ptr == s.data() + s.size();
  if (s == "null" || s == "none")
    v = nullptr;
  else if (s == "true" || s == "false")
    v = (s == "true");
  else if (is_number && s.find_first_of(".eE") == std::string::npos && std::abs(d) < 9e18)
    v = static_cast<long long>(d);  // (larger values stay doubles and fail as non-integers)
  else if (is_number)
    v = d;
  else
    v = s;
  nlohmann::json j;
  if (name.starts_with("max_distance.")) {
    j["max_distance"][std::string(name.substr(13))] = v;
  } else if (name.starts_with("kalman.")) {
    // kalman.KEY or kalman.KEY.CLASS
    const std::string_view rest = name.substr(7);
    const auto dot = rest.find('.');
    if (dot == std::string_view::npos)
      j["kalman"][std::string(rest)] = v;
    else
      j["kalman"][std::string(rest.substr(0, dot))][std::string(rest.substr(dot + 1))] = v;
  } else if (name.starts_with("fusion.max_distance.") || name.starts_with("fusion.relink_max_distance.")) {
    const auto dot = name.rfind('.');
    j["fusion"][std::string(name.substr(7, dot - 7))][std::string(name.substr(dot + 1))] = v;
  } else if (name.starts_with("fusion.")) {
    j["fusion"][std::string(name.substr(7))] = v;
  } else if (name == "tracked_classes" || name == "output_classes") {
    auto a = nlohmann::json::array();
    std::string_view rest = value;
    while (!rest.empty()) {
      const auto comma = rest.find(',');
      a.push_back(std::string(rest.substr(0, comma)));
      rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    }
    j[std::string(name)] = a;
  } else {
    j[std::string(name)] = v;
  }
  c = apply_json(c, j, "parameter " + excerpt(name), Checks::values);
}

void validate(const TrackerConfig& c) {
  check(c, Checks::all);
}

namespace {

void check(const TrackerConfig& c, Checks checks) {
  auto fail = [](const std::string& what) { throw ConfigError("invalid tracker config: " + what); };
  ClassSet with_own;
  for (const auto& e : c.per_class) {
    const std::string name(class_name(e.cls));
    if (with_own.contains(e.cls)) fail("per_class lists " + name + " twice");
    // Also after --classes / --output-classes changed the shared lists: an entry must stay meaningful.
    if (!c.output_classes.contains(e.cls) || !c.tracked_classes.contains(e.cls))
      fail("per_class." + name + ": " + name + " is not a tracked output class");
    with_own.insert(e.cls);
    if (!e.config.per_class.empty()) fail("per_class entries cannot have per_class entries");
    check(e.config, Checks::values);
  }
  if (c.tracked_classes.empty()) fail("no tracked classes");
  for (std::size_t i = 0; i < kNumDetectionClasses; ++i) {
    if (!(c.max_distance[i] >= 0) || !std::isfinite(c.max_distance[i])) {
      fail("max_distance." + std::string(kClassNames[i]) + " must be a finite number >= 0");
    }
    if (c.output_classes.contains(static_cast<ObjectClass>(i)) &&
        !is_tracking_class(static_cast<ObjectClass>(i))) {
      fail("output class " + std::string(kClassNames[i]) + " is not a nuScenes tracking class");
    }
  }
  if (!(c.decay >= 0 && c.decay <= 1)) fail("decay must be in [0, 1]");
  if (c.max_age < 1) fail("max_age must be >= 1");
  if (c.min_hits < 0) fail("min_hits must be >= 0");
  if (c.max_boxes_per_sample < 1) fail("max_boxes_per_sample must be >= 1");
  for (const auto* t : {&c.activation_threshold, &c.deletion_threshold, &c.detection_threshold}) {
    if (*t && !std::isfinite(**t)) fail("thresholds must be finite numbers or null");
  }
  kalman::validate(c.kalman);
  if (checks == Checks::values) return;
  // After the values: the shared keys first, as an entry inherits them (and so the same message). A shared
  // tracker that is not run (every class it would write has an entry) ignores nothing.
  if (const auto moot = moot_lifecycle_key(c);
      !moot.empty() && (c.per_class.empty() || split_by_class(c).size() > c.per_class.size()))
    fail(moot);
  for (const auto& e : c.per_class) {
    if (const auto moot = moot_lifecycle_key(e.config); !moot.empty())
      fail("per_class." + std::string(class_name(e.cls)) + ": " + moot);
  }
}

}  // namespace

void validate_runnable(const TrackerConfig& c) {
  validate(c);
  const auto check = [](const TrackerConfig& t) {
    if (t.lifecycle == Lifecycle::score && t.score_update == ScoreUpdate::learned && !t.score_network)
      throw ConfigError(
          "invalid tracker config: score_update learned needs a model: score_model FILE (--score-model)");
  };
  check(c);
  for (const auto& e : c.per_class) check(e.config);
}

TrackerConfig load_config(const std::string& name_or_path) {
  const ConfigText config = read_config_text(name_or_path, PresetKind::tracker);
  if (!config.warning.empty()) spdlog::warn("{}", config.warning);
  return parse_config_text(config.text, config.source);
}

}  // namespace scoretrack::tracking
