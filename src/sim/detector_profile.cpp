#include "scoretrack/sim/detector_profile.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/core/input_file.hpp"
#include "scoretrack/io/json_parse.hpp"

namespace scoretrack::sim {
namespace {

constexpr std::string_view kProfiles[] = {"centerpoint", "noisy", "thresholded", "camera"};

std::string profile_list() {
  std::string out;
  for (const auto p : kProfiles) out += (out.empty() ? "" : ", ") + std::string(p);
  return out;
}

double number(const nlohmann::json& v, const std::string& where, double lo, double hi) {
  if (!v.is_number()) throw ConfigError(where + ": expected a number");
  const double x = v.get<double>();
  if (!std::isfinite(x) || x < lo || x > hi)
    throw ConfigError(where + ": must be in [" + nlohmann::json(lo).dump() + ", " +
                      nlohmann::json(hi).dump() + "]");
  return x;
}

}  // namespace

std::vector<std::string> detector_profile_names() {
  return {std::begin(kProfiles), std::end(kProfiles)};
}

DetectorParams apply_detector_profile(DetectorParams p, std::string_view profile) {
  if (profile == "centerpoint") return p;
  if (profile == "noisy") {
    p.position_error_scale = 2.0;
    p.velocity_error_scale = 2.0;
    return p;
  }
  if (profile == "thresholded") {
    p.min_output_score = 0.6;
    return p;
  }
  if (profile == "camera") {
    p.depth_sigma_per_m = 0.04;
    p.position_error_scale = 1.5;
    p.velocity_error_scale = 4.0;
    p.velocity_missing_probability = 0.3;
    for (auto& c : p.per_class) {
      c.max_recall *= 0.8;
      c.range50 *= 0.75;
    }
    return p;
  }
  throw ConfigError("unknown detector profile '" + excerpt(profile) + "' (known: " + profile_list() + ")");
}

DetectorParams apply_detector_model_file(DetectorParams p, const std::filesystem::path& file) {
  const std::string src = file.string();
  const std::string text = read_input_file(file, InputFileKind::config);
  nlohmann::json j;
  try {
    j = io::parse_json(text, src, io::JsonKind::config);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(src + ": malformed JSON at byte " + std::to_string(e.byte));
  } catch (const nlohmann::json::exception&) {
    throw ConfigError(src + ": a number is out of range");
  }
  if (!j.is_object()) throw ConfigError(src + ": a detector model must be a JSON object");
  if (const auto it = j.find("profile"); it != j.end()) {
    if (!it->is_string()) throw ConfigError(src + ": \"profile\": expected a string");
    try {
      p = apply_detector_profile(p, it->get<std::string>());
    } catch (const ConfigError& e) {
      throw ConfigError(src + ": \"profile\": " + e.what());
    }
  }
  // Field name, the member, its allowed range.
  struct Field {
    const char* name;
    double DetectorParams::*member;
    double lo, hi;
  };
  static constexpr Field kFields[] = {
      {"noise_scale", &DetectorParams::noise_scale, 0.0, 100.0},
      {"position_error_scale", &DetectorParams::position_error_scale, 0.0, 100.0},
      {"velocity_error_scale", &DetectorParams::velocity_error_scale, 0.0, 100.0},
      {"depth_sigma_per_m", &DetectorParams::depth_sigma_per_m, 0.0, 1.0},
      {"velocity_missing_probability", &DetectorParams::velocity_missing_probability, 0.0, 1.0},
      {"min_output_score", &DetectorParams::min_output_score, 0.0, 1.0},
      {"score_threshold", &DetectorParams::score_threshold, 0.0, 1.0},
      {"duplicate_probability", &DetectorParams::duplicate_probability, 0.0, 1.0},
      {"false_positives_per_head", &DetectorParams::false_positives_per_head, 0.0, 1000.0},
      {"confident_false_positives", &DetectorParams::confident_false_positives, 0.0, 100.0},
      {"score_sigma", &DetectorParams::score_sigma, 0.0, 10.0},
      {"burst_enter", &DetectorParams::burst_enter, 0.0, 1.0},
      {"burst_exit", &DetectorParams::burst_exit, 0.0, 1.0},
      {"velocity_sigma0", &DetectorParams::velocity_sigma0, 0.0, 100.0},
      {"velocity_sigma_per_m", &DetectorParams::velocity_sigma_per_m, 0.0, 10.0},
  };
  struct ClassField {
    const char* name;
    double DetectorClassParams::*member;
    double lo, hi;
  };
  static constexpr ClassField kClassFields[] = {
      {"max_recall", &DetectorClassParams::max_recall, 0.0, 1.0},
      {"range50", &DetectorClassParams::range50, 1.0, 1000.0},
      {"range_width", &DetectorClassParams::range_width, 0.1, 1000.0},
      {"centre_sigma0", &DetectorClassParams::centre_sigma0, 0.0, 100.0},
      {"centre_sigma_per_m", &DetectorClassParams::centre_sigma_per_m, 0.0, 10.0},
      {"yaw_sigma0", &DetectorClassParams::yaw_sigma0, 0.0, 10.0},
      {"flip_probability", &DetectorClassParams::flip_probability, 0.0, 1.0},
      {"score_offset", &DetectorClassParams::score_offset, -20.0, 20.0},
  };
  for (const auto& [key, value] : j.items()) {
    const std::string where = src + ": \"" + excerpt(key) + "\"";
    if (key == "profile" || key == "description") continue;
    if (key == "per_class") {
      if (!value.is_object()) throw ConfigError(where + ": expected an object {class: {field: number}}");
      for (const auto& [cls_name, fields] : value.items()) {
        const auto cls = parse_class(cls_name);
        if (!cls) throw ConfigError(where + ": unknown class '" + excerpt(cls_name) + "'");
        if (!fields.is_object()) throw ConfigError(where + "." + excerpt(cls_name) + ": expected an object");
        for (const auto& [field, v] : fields.items()) {
          const ClassField* f = nullptr;
          for (const auto& c : kClassFields) f = field == c.name ? &c : f;
          const std::string at = where + "." + excerpt(cls_name) + "." + excerpt(field);
          if (!f) throw ConfigError(at + ": unknown key");
          p.per_class[class_index(*cls)].*(f->member) = number(v, at, f->lo, f->hi);
        }
      }
      continue;
    }
    const Field* f = nullptr;
    for (const auto& c : kFields) f = key == c.name ? &c : f;
    if (!f) throw ConfigError(where + ": unknown key");
    p.*(f->member) = number(value, where, f->lo, f->hi);
  }
  return p;
}

}  // namespace scoretrack::sim
