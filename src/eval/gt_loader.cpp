// Ground truth from the nuScenes tables, as the devkit's load_gt + add_center_dist + the sample chain of
// create_tracks, keeping only what the split needs.
#include <spdlog/spdlog.h>

#include <unordered_map>
#include <unordered_set>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/eval/ground_truth.hpp"
#include "scoretrack/eval/table_stream.hpp"
#include "scoretrack/io/splits.hpp"

namespace scoretrack::eval {
namespace {

// devkit category_to_tracking_name
std::optional<ObjectClass> tracking_class_of(std::string_view category) {
  if (category == "vehicle.bicycle") return ObjectClass::bicycle;
  if (category == "vehicle.bus.bendy" || category == "vehicle.bus.rigid") return ObjectClass::bus;
  if (category == "vehicle.car") return ObjectClass::car;
  if (category == "vehicle.motorcycle") return ObjectClass::motorcycle;
  if (category == "human.pedestrian.adult" || category == "human.pedestrian.child" ||
      category == "human.pedestrian.construction_worker" || category == "human.pedestrian.police_officer") {
    return ObjectClass::pedestrian;
  }
  if (category == "vehicle.trailer") return ObjectClass::trailer;
  if (category == "vehicle.truck") return ObjectClass::truck;
  return std::nullopt;
}

constexpr std::string_view kRackCategory = "static_object.bicycle_rack";

struct SceneRecord {
  std::string token, name, first, last;
  std::int64_t nbr_samples = -1;
};

struct SampleRecord {
  std::string scene_token;
  std::string next;
  std::int64_t timestamp = 0;
  std::size_t index = 0;  // record index, for messages
};

// Streams a table; the reader's path reference lives as long as the stream.
template <typename Fn>
std::size_t for_each_record(const std::filesystem::path& path, Fn&& fn) {
  TableStream ts(path);
  return ts.for_each([&](simdjson::ondemand::object& o, std::size_t i) {
    RecordReader r(o, ts.path(), i);
    fn(r, i);
  });
}

}  // namespace

GroundTruth load_ground_truth(const GtLoadRequest& req) {
  const std::filesystem::path dir = req.dataroot / req.version;
  if (!std::filesystem::is_directory(dir)) {
    throw InputError(dir.string(), "", "database version folder does not exist");
  }
  const auto table = [&](const char* name) { return dir / (std::string(name) + ".json"); };

  GroundTruth gt;
  std::vector<std::string> scene_names;
  if (!req.scenes.empty()) {
    scene_names = req.scenes;
    gt.split = "scenes " + std::to_string(scene_names.size());
    gt.custom_split = true;
  } else {
    scene_names = io::resolve_split(req.split, req.version, dir.string());
    gt.split = req.split;
    gt.custom_split = !io::official_split_scenes(req.split).has_value();
  }
  // Every table must exist before we spend time streaming the big ones.
  for (const char* name : {"scene", "sample", "sample_annotation", "instance", "category", "sample_data",
                           "calibrated_sensor", "sensor", "ego_pose"}) {
    if (!std::filesystem::is_regular_file(table(name)))
      throw InputError(table(name).string(), "", "missing table");
  }

  // scene: the split's scenes, in split order.
  std::unordered_map<std::string, std::size_t> wanted;
  for (std::size_t i = 0; i < scene_names.size(); ++i) wanted.emplace(scene_names[i], i);
  std::vector<std::optional<SceneRecord>> scenes(scene_names.size());
  for_each_record(table("scene"), [&](RecordReader& r, std::size_t) {
    const std::string name(r.string("name"));
    const auto it = wanted.find(name);
    if (it == wanted.end()) return;
    SceneRecord s;
    s.name = name;
    s.token = std::string(r.string("token"));
    s.first = std::string(r.string("first_sample_token"));
    s.last = std::string(r.string("last_sample_token"));
    scenes[it->second] = std::move(s);
  });
  std::size_t missing_scenes = 0;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    if (scenes[i]) continue;
    if (!req.scenes.empty())
      throw InputError(table("scene").string(), "scene " + excerpt(scene_names[i]), "no such scene");
    ++missing_scenes;
  }
  if (missing_scenes == scenes.size()) {
    throw InputError(table("scene").string(), "",
                     "none of the " + std::to_string(scenes.size()) + " scenes of split '" + gt.split +
                         "' is in the database");
  }
  if (missing_scenes)
    spdlog::warn("{} of {} scenes of split '{}' are not in the database", missing_scenes, scenes.size(),
                 gt.split);
  std::unordered_map<std::string, std::size_t> scene_by_token;
  for (std::size_t i = 0; i < scenes.size(); ++i)
    if (scenes[i]) scene_by_token.emplace(scenes[i]->token, i);

  // sample: the split's samples.
  std::unordered_map<std::string, SampleRecord> samples;
  for_each_record(table("sample"), [&](RecordReader& r, std::size_t i) {
    const std::string_view scene_token = r.string("scene_token");
    if (!scene_by_token.count(std::string(scene_token))) return;
    SampleRecord s;
    s.scene_token = std::string(scene_token);
    s.timestamp = r.integer("timestamp");
    s.next = std::string(r.string("next"));
    s.index = i;
    const std::string token(r.string("token"));
    if (!samples.emplace(token, std::move(s)).second)
      throw InputError(table("sample").string(), "record " + std::to_string(i),
                       "duplicate token " + excerpt(token));
  });

  // Sample chains, first_sample_token along `next` to last_sample_token.
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    if (!scenes[i]) continue;
    const SceneRecord& sr = *scenes[i];
    GtScene scene;
    scene.token = sr.token;
    scene.name = sr.name;
    std::string cur = sr.first;
    while (true) {
      const auto it = samples.find(cur);
      if (it == samples.end() || it->second.scene_token != sr.token) {
        throw InputError(
            table("sample").string(), "scene " + excerpt(sr.name),
            "sample chain broken at token '" + excerpt(cur) + "' before reaching last_sample_token");
      }
      if (scene.samples.size() > samples.size())
        throw InputError(table("sample").string(), "scene " + excerpt(sr.name), "sample chain loops");
      GtSample s;
      s.token = cur;
      s.timestamp = it->second.timestamp;
      scene.samples.push_back(std::move(s));
      if (cur == sr.last) break;
      cur = it->second.next;
    }
    gt.scenes.push_back(std::move(scene));
  }
  gt.build_index();

  // sensor -> calibrated_sensor: which calibrations are LIDAR_TOP.
  std::unordered_set<std::string> lidar_sensors, lidar_calibrations;
  for_each_record(table("sensor"), [&](RecordReader& r, std::size_t) {
    const std::string token(r.string("token"));
    if (r.string("channel") == "LIDAR_TOP") lidar_sensors.insert(token);
  });
  for_each_record(table("calibrated_sensor"), [&](RecordReader& r, std::size_t) {
    const std::string token(r.string("token"));
    if (lidar_sensors.count(std::string(r.string("sensor_token")))) lidar_calibrations.insert(token);
  });

  // sample_data: the LIDAR_TOP key frame of each split sample (the last one in table order wins, as in
  // the devkit's sample['data'] index).
  std::unordered_map<std::string, std::string> pose_of_sample;
  std::string st;  // reused: the big tables' tokens are looked up without an allocation per record
  for_each_record(table("sample_data"), [&](RecordReader& r, std::size_t) {
    st.assign(r.string("sample_token"));
    if (!gt.find(st)) return;
    if (!r.boolean("is_key_frame")) return;
    if (!lidar_calibrations.count(std::string(r.string("calibrated_sensor_token")))) return;
    pose_of_sample[st] = std::string(r.string("ego_pose_token"));
  });
  std::unordered_map<std::string, Vec3> poses;
  for (const auto& [sample, pose] : pose_of_sample) poses.emplace(pose, Vec3{});
  std::unordered_set<std::string> found_poses;
  std::string pose_token;
  for_each_record(table("ego_pose"), [&](RecordReader& r, std::size_t) {
    pose_token.assign(r.string("token"));
    const auto it = poses.find(pose_token);
    if (it == poses.end()) return;
    it->second = r.numbers<3>("translation");
    found_poses.insert(pose_token);
  });
  for (auto& scene : gt.scenes) {
    for (auto& s : scene.samples) {
      const auto it = pose_of_sample.find(s.token);
      if (it == pose_of_sample.end()) {
        throw InputError(table("sample_data").string(), sample_place(s.token),
                         "no LIDAR_TOP key frame for this sample");
      }
      if (!found_poses.count(it->second)) {
        throw InputError(table("ego_pose").string(), "token " + excerpt(it->second),
                         "ego pose of sample " + excerpt(s.token) + " is missing");
      }
      s.ego_translation = poses.at(it->second);
    }
  }

  // category -> instance: the tracking class (or rack) of each instance.
  std::unordered_map<std::string, std::string> category_name;
  for_each_record(table("category"), [&](RecordReader& r, std::size_t) {
    const std::string token(r.string("token"));
    category_name[token] = std::string(r.string("name"));
  });
  enum class Kind : std::uint8_t { ignored, rack, tracked };
  struct InstanceKind {
    Kind kind = Kind::ignored;
    ObjectClass cls = ObjectClass::car;
  };
  std::unordered_map<std::string, InstanceKind> instances;
  for_each_record(table("instance"), [&](RecordReader& r, std::size_t) {
    const std::string token(r.string("token"));
    const std::string cat(r.string("category_token"));
    const auto it = category_name.find(cat);
    if (it == category_name.end()) r.fail("category_token", "unknown category " + excerpt(cat));
    InstanceKind k;
    if (it->second == kRackCategory) {
      k.kind = Kind::rack;
    } else if (const auto c = tracking_class_of(it->second)) {
      k.kind = Kind::tracked;
      k.cls = *c;
    }
    instances[token] = k;
  });

  // sample_annotation: GT boxes and racks of the split's samples, in table order.
  const std::size_t annotations =
      for_each_record(table("sample_annotation"), [&](RecordReader& r, std::size_t) {
        st.assign(r.string("sample_token"));
        const auto ref = gt.find(st);
        if (!ref) return;
        const std::string instance(r.string("instance_token"));
        const auto it = instances.find(instance);
        if (it == instances.end()) r.fail("instance_token", "unknown instance " + excerpt(instance));
        if (it->second.kind == Kind::ignored) return;
        GtSample& s = gt.scenes[ref->scene].samples[ref->sample];
        if (it->second.kind == Kind::rack) {
          s.racks.push_back({r.numbers<3>("translation"), r.numbers<3>("size"), r.numbers<4>("rotation")});
          return;
        }
        GtBox b;
        b.translation = r.numbers<3>("translation");
        b.size = r.numbers<3>("size");
        b.rotation = r.numbers<4>("rotation");
        // Python adds without overflow; counts this large are no point counts (and would overflow here).
        constexpr std::int64_t kMaxPoints = 1'000'000'000;
        const std::int64_t lidar = r.integer("num_lidar_pts");
        const std::int64_t radar = r.integer("num_radar_pts");
        if (lidar < -kMaxPoints || lidar > kMaxPoints) r.fail("num_lidar_pts", "out of range");
        if (radar < -kMaxPoints || radar > kMaxPoints) r.fail("num_radar_pts", "out of range");
        b.num_pts = static_cast<int>(lidar + radar);
        b.name = it->second.cls;
        b.instance_token = instance;
        s.boxes.push_back(std::move(b));
      });
  if (req.split == "test" && req.scenes.empty() && annotations == 0) {
    throw InputError(table("sample_annotation").string(), "",
                     "the test split has no annotations to evaluate against");
  }
  return gt;
}

}  // namespace scoretrack::eval
