#include "scoretrack/io/frames.hpp"

#include <simdjson.h>

#include <nlohmann/json.hpp>
#include <unordered_map>
#include <unordered_set>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/core/input_file.hpp"
#include "scoretrack/io/json_parse.hpp"
#include "scoretrack/io/splits.hpp"

namespace scoretrack::io {

void validate_frames(const std::vector<Frame>& frames, const std::string& source) {
  std::unordered_set<std::string_view> seen;
  seen.reserve(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Frame& f = frames[i];
    const std::string place = "frame " + std::to_string(i) + " (token " + excerpt(f.token) + ")";
    if (!seen.insert(f.token).second) throw InputError(source, place, "duplicate sample token");
    if (i == 0 && !f.first)
      throw InputError(source, place, "the first frame must start a scene (\"first\": true)");
    if (!std::isfinite(f.timestamp)) throw InputError(source, place, "non-finite timestamp");
    if (i > 0 && !f.first && !(f.timestamp > frames[i - 1].timestamp)) {
      throw InputError(source, place, "timestamp does not increase inside its scene");
    }
  }
}

std::vector<Frame> read_frames_meta(const std::filesystem::path& path) {
  const std::string text = read_input_file(path);
  if (text.empty()) throw InputError(path.string(), "", "empty file");
  nlohmann::json doc;
  try {
    doc = parse_json(text, path.string(), JsonKind::input);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path.string(), "byte " + std::to_string(e.byte), "malformed JSON");
  } catch (const nlohmann::json::exception&) {  // out_of_range: a number beyond double's range
    throw InputError(path.string(), "", "a number is out of range");
  }
  const auto it = doc.is_object() ? doc.find("frames") : doc.end();
  if (it == doc.end() || !it->is_array()) throw InputError(path.string(), "", "expected {\"frames\": [...]}");
  std::vector<Frame> frames;
  frames.reserve(it->size());
  for (std::size_t i = 0; i < it->size(); ++i) {
    const auto& f = (*it)[i];
    const std::string place = "frame " + std::to_string(i);
    if (!f.is_object()) throw InputError(path.string(), place, "a frame must be an object");
    const auto tok = f.find("token");
    const auto ts = f.find("timestamp");
    const auto first = f.find("first");
    if (tok == f.end() || !tok->is_string())
      throw InputError(path.string(), place, "\"token\" must be a string");
    if (ts == f.end() || !ts->is_number())
      throw InputError(path.string(), place, "\"timestamp\" must be a number");
    if (first == f.end() || !first->is_boolean()) {
      throw InputError(path.string(), place, "\"first\" must be a boolean");
    }
    frames.push_back({tok->get<std::string>(), ts->get<double>(), first->get<bool>()});
  }
  if (frames.empty()) throw InputError(path.string(), "", "no frames");
  validate_frames(frames, path.string());
  return frames;
}

namespace {

struct SampleRecord {
  std::int64_t timestamp = 0;
  std::string next;
  std::string scene_token;
};

simdjson::padded_string load_table(const std::filesystem::path& path) {
  simdjson::padded_string text;
  if (simdjson::padded_string::load(path.string()).get(text)) {
    throw InputError(path.string(), "", "cannot read table (missing?)");
  }
  return text;
}

std::string get_string_field(simdjson::ondemand::object& obj, const char* key, const std::string& file,
                             std::size_t index) {
  std::string_view v;
  if (obj[key].get_string().get(v)) {
    throw InputError(file, "record " + std::to_string(index),
                     std::string("missing or non-string field \"") + key + "\"");
  }
  return std::string(v);
}

// Calls `fn(record, index)` for every object of a table (a JSON array of records). Tables needed for the
// frame order are small (sample.json of v1.0-trainval is about 10 MB), so one parse of the file is fine.
template <typename Fn>
void for_each_record(const std::string& file, Fn&& fn) {
  auto text = load_table(file);
  simdjson::ondemand::parser parser;
  try {
    auto doc = parser.iterate(text);
    std::size_t i = 0;
    for (auto rec : doc.get_array()) {
      simdjson::ondemand::object obj = rec.get_object();
      fn(obj, i++);
    }
  } catch (const simdjson::simdjson_error& e) {
    throw InputError(file, "", std::string("malformed table: ") + e.what());
  }
}

}  // namespace

std::vector<Frame> frames_from_tables(const std::filesystem::path& dataroot, const std::string& version,
                                      const std::vector<std::string>& scene_names, SceneSelection selection) {
  const auto dir = dataroot / version;
  if (!std::filesystem::is_directory(dir)) throw InputError(dir.string(), "", "no such database directory");

  // scene.json: name -> (first sample, number of samples).
  struct SceneRecord {
    std::string first_sample;
    std::string last_sample;
    std::int64_t nbr_samples = -1;
  };
  std::unordered_map<std::string, SceneRecord> scenes;
  std::unordered_map<std::string, std::string> scene_token_by_name;
  const auto scene_file = (dir / "scene.json").string();
  for_each_record(scene_file, [&](simdjson::ondemand::object& obj, std::size_t i) {
    SceneRecord s;
    const std::string token = get_string_field(obj, "token", scene_file, i);
    const std::string name = get_string_field(obj, "name", scene_file, i);
    s.first_sample = get_string_field(obj, "first_sample_token", scene_file, i);
    s.last_sample = get_string_field(obj, "last_sample_token", scene_file, i);
    std::int64_t n = -1;
    if (!obj["nbr_samples"].get_int64().get(n)) s.nbr_samples = n;
    scene_token_by_name[name] = token;
    scenes.emplace(name, std::move(s));
  });
  std::unordered_map<std::string, SampleRecord> samples;
  const auto sample_table = (dir / "sample.json").string();
  for_each_record(sample_table, [&](simdjson::ondemand::object& obj, std::size_t i) {
    SampleRecord s;
    const std::string token = get_string_field(obj, "token", sample_table, i);
    if (obj["timestamp"].get_int64().get(s.timestamp)) {
      throw InputError(sample_table, "record " + std::to_string(i) + " (token " + excerpt(token) + ")",
                       "\"timestamp\" must be an integer");
    }
    s.scene_token = get_string_field(obj, "scene_token", sample_table, i);
    s.next = get_string_field(obj, "next", sample_table, i);
    samples.emplace(token, std::move(s));
  });

  std::vector<Frame> frames;
  const std::string sample_file = (dir / "sample.json").string();
  for (const auto& name : scene_names) {
    const auto it = scenes.find(name);
    if (it == scenes.end()) {
      if (selection == SceneSelection::present_only) continue;
      throw InputError((dir / "scene.json").string(), excerpt(name), "scene not in the database");
    }
    std::string token = it->second.first_sample;
    std::string last;
    bool first = true;
    std::int64_t count = 0;
    while (!token.empty()) {
      const auto s = samples.find(token);
      if (s == samples.end())
        throw InputError(sample_file, sample_place(token) + " of " + excerpt(name), "sample not in table");
      if (s->second.scene_token != scene_token_by_name[name]) {
        throw InputError(sample_file, sample_place(token), "belongs to another scene than " + excerpt(name));
      }
      frames.push_back({token, static_cast<double>(s->second.timestamp) * 1e-6, first});
      first = false;
      last = token;
      token = s->second.next;
      if (++count > static_cast<std::int64_t>(samples.size())) {
        throw InputError(sample_file, excerpt(name), "cycle in the sample chain");
      }
    }
    if (last != it->second.last_sample) {
      throw InputError(sample_file, excerpt(name), "the sample chain does not end at last_sample_token");
    }
    if (it->second.nbr_samples >= 0 && it->second.nbr_samples != count) {
      throw InputError((dir / "scene.json").string(), excerpt(name),
                       "nbr_samples does not match the sample chain");
    }
  }
  if (frames.empty())
    throw InputError((dir / "scene.json").string(), "", "none of the selected scenes is in the database");
  validate_frames(frames, sample_file);
  return frames;
}

std::vector<Frame> resolve_frames(const FrameSource& a) {
  if (!a.frames.empty()) {
    if (!a.dataroot.empty()) throw ConfigError("give either --frames or --dataroot, not both");
    if (!a.scenes.empty() || !a.split.empty()) {
      throw ConfigError(
          "--split and --scenes select scenes from the tables (--dataroot); with --frames the "
          "frame list decides");
    }
    return read_frames_meta(a.frames);
  }
  if (a.dataroot.empty()) {
    throw ConfigError("track needs a frame order: --frames FILE or --dataroot DIR --split S");
  }
  if (!a.scenes.empty() && !a.split.empty()) throw ConfigError("give either --split or --scenes, not both");
  if (!a.scenes.empty())
    return frames_from_tables(a.dataroot, a.version, a.scenes, SceneSelection::all_required);
  if (a.split.empty()) throw ConfigError("--dataroot needs --split or --scenes");
  return frames_from_tables(a.dataroot, a.version,
                            resolve_split(a.split, a.version, a.dataroot + "/" + a.version),
                            SceneSelection::present_only);
}

}  // namespace scoretrack::io
