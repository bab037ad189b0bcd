#include "database_writer.hpp"

#include <array>
#include <string_view>

#include "scoretrack/core/error.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/sim/categories.hpp"
#include "scoretrack/sim/portable_math.hpp"

namespace scoretrack::sim {
namespace {

// A valid 1x1 grayscale PNG (one white pixel): the devkit only checks that the mask file exists and
// reads it lazily; a real semantic prior cannot be shipped.
constexpr std::array<unsigned char, 67> kMaskPng = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00,
    0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x00, 0x00, 0x00, 0x00, 0x3a, 0x7e, 0x9b, 0x55, 0x00,
    0x00, 0x00, 0x0a, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xf8, 0x0f, 0x00, 0x01, 0x01, 0x01, 0x00,
    0xb1, 0x38, 0xf6, 0x14, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

constexpr std::array<std::string_view, 13> kTables = {
    "category",          "attribute",         "visibility", "instance", "sensor",
    "calibrated_sensor", "ego_pose",          "log",        "scene",    "sample",
    "sample_data",       "sample_annotation", "map"};

void numbers(io::JsonWriter& j, std::initializer_list<double> values) {
  j.raw('[');
  bool first = true;
  for (const double v : values) {
    if (!first) j.raw(", ");
    first = false;
    j.number(v);
  }
  j.raw(']');
}

void z_rotation(io::JsonWriter& j, double yaw) {
  numbers(j, {pmath::cos(yaw / 2), 0.0, 0.0, pmath::sin(yaw / 2)});
}

}  // namespace

DatabaseWriter::DatabaseWriter(const std::filesystem::path& dataroot, const std::string& version,
                               const TokenFactory& tokens, bool full_sensor_set)
    : dataroot_(dataroot),
      table_dir_(dataroot / version),
      tokens_(tokens),
      full_sensor_set_(full_sensor_set) {
  std::filesystem::create_directories(table_dir_);
  std::filesystem::create_directories(dataroot_ / "maps");
  for (const auto table : kTables) {
    files_.push_back(std::make_unique<StreamedJsonFile>(table_dir_ / (std::string(table) + ".json")));
    files_.back()->json().raw("[\n");
  }
  scene_ = &open("scene");
  sample_ = &open("sample");
  sample_data_ = &open("sample_data");
  ego_pose_ = &open("ego_pose");
  calibrated_sensor_ = &open("calibrated_sensor");
  instance_ = &open("instance");
  annotation_ = &open("sample_annotation");
}

DatabaseWriter::~DatabaseWriter() = default;

StreamedJsonFile& DatabaseWriter::open(const std::string& table) {
  for (std::size_t i = 0; i < kTables.size(); ++i) {
    if (kTables[i] == table) return *files_[i];
  }
  return *files_[0];  // not reached: every caller names one of kTables
}

void DatabaseWriter::add_scene(const SceneInfo& scene, const std::string& log_token,
                               const std::string& logfile, const SceneWorld& world, Rng* sensor_rng) {
  const std::size_t s = scene.index;
  const std::size_t n = world.timestamps_us.size();
  const auto tok = [&](TokenKind kind, std::size_t index) { return tokens_.make(kind, s, index); };
  const auto sample_tok = [&](std::size_t k) { return k < n ? tok(TokenKind::sample, k) : std::string(); };
  const auto data_tok = [&](std::size_t k) { return k < n ? tok(TokenKind::sample_data, k) : std::string(); };
  const std::string lidar_sensor = tokens_.make(TokenKind::sensor, 0, kLidarTopSensor);
  const std::string calibration = tok(TokenKind::calibrated_sensor, 0);

  {
    auto& j = scene_->element();
    j.raw("{\"token\": ").string(tok(TokenKind::scene, 0));
    j.raw(", \"log_token\": ").string(log_token);
    j.raw(", \"nbr_samples\": ").integer(static_cast<std::int64_t>(n));
    j.raw(", \"first_sample_token\": ").string(sample_tok(0));
    j.raw(", \"last_sample_token\": ").string(sample_tok(n - 1));
    j.raw(", \"name\": ").string(scene.name);
    j.raw(", \"description\": ").string(scene.description).raw('}');
  }
  if (full_sensor_set_) {
    if (!sensor_rng) throw Error("DatabaseWriter: the full sensor set needs a random stream");
    add_sensor_records(scene, logfile, world, *sensor_rng);
  } else {
    auto& j = calibrated_sensor_->element();
    j.raw("{\"token\": ").string(calibration);
    j.raw(", \"sensor_token\": ").string(lidar_sensor);
    j.raw(", \"translation\": ");
    numbers(j, {world.lidar_translation[0], world.lidar_translation[1], world.lidar_translation[2]});
    j.raw(", \"rotation\": ");
    z_rotation(j, world.lidar_yaw);
    j.raw(", \"camera_intrinsic\": []}");
  }
  for (std::size_t k = 0; k < n; ++k) {
    const std::int64_t ts = world.timestamps_us[k];
    const std::string sample = sample_tok(k);
    const std::string pose = tok(TokenKind::ego_pose, k);
    {
      auto& j = sample_->element();
      j.raw("{\"token\": ").string(sample).raw(", \"timestamp\": ").integer(ts);
      j.raw(", \"prev\": ").string(k == 0 ? std::string() : sample_tok(k - 1));
      j.raw(", \"next\": ").string(sample_tok(k + 1));
      j.raw(", \"scene_token\": ").string(tok(TokenKind::scene, 0)).raw('}');
    }
    if (full_sensor_set_) continue;  // sample_data and ego poses came with the sensor records
    {
      auto& j = ego_pose_->element();
      j.raw("{\"token\": ").string(pose).raw(", \"timestamp\": ").integer(ts);
      j.raw(", \"rotation\": ");
      z_rotation(j, world.ego[k].yaw);
      j.raw(", \"translation\": ");
      numbers(j, {world.ego[k].x, world.ego[k].y, 0.0});
      j.raw('}');
    }
    {
      auto& j = sample_data_->element();
      j.raw("{\"token\": ").string(data_tok(k)).raw(", \"sample_token\": ").string(sample);
      j.raw(", \"ego_pose_token\": ").string(pose).raw(", \"calibrated_sensor_token\": ").string(calibration);
      j.raw(", \"timestamp\": ").integer(ts);
      j.raw(", \"fileformat\": \"pcd\", \"is_key_frame\": true, \"height\": 0, \"width\": 0");
      j.raw(", \"filename\": ")
          .string("samples/LIDAR_TOP/" + logfile + "__LIDAR_TOP__" + std::to_string(ts) + ".pcd.bin");
      j.raw(", \"prev\": ").string(k == 0 ? std::string() : data_tok(k - 1));
      j.raw(", \"next\": ").string(data_tok(k + 1)).raw('}');
    }
  }

  // Annotation indices in table order (key frame by key frame, objects in scene order); an instance's
  // chain links its annotations in time, across gaps where it left the annotation range.
  const std::size_t agents = world.agents.size();
  constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  std::vector<std::uint32_t> index(agents * n, kNone);
  std::uint32_t next_index = 0;
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t a = 0; a < agents; ++a) {
      if (world.agents[a].frames[k].annotated) index[a * n + k] = next_index++;
    }
  }
  std::vector<std::uint32_t> instance_of(agents, kNone);
  std::uint32_t instance_count = 0;
  for (std::size_t a = 0; a < agents; ++a) {
    std::uint32_t first = kNone, last = kNone, count = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t i = index[a * n + k];
      if (i == kNone) continue;
      if (first == kNone) first = i;
      last = i;
      ++count;
    }
    if (count == 0) continue;
    instance_of[a] = instance_count;
    auto& j = instance_->element();
    j.raw("{\"token\": ").string(tok(TokenKind::instance, instance_count));
    j.raw(", \"category_token\": ")
        .string(tokens_.make(TokenKind::category, 0, static_cast<std::size_t>(world.agents[a].category)));
    j.raw(", \"nbr_annotations\": ").integer(count);
    j.raw(", \"first_annotation_token\": ").string(tok(TokenKind::sample_annotation, first));
    j.raw(", \"last_annotation_token\": ").string(tok(TokenKind::sample_annotation, last)).raw('}');
    ++instance_count;
  }
  // Neighbouring annotations of each (agent, key frame) along the instance's chain.
  std::vector<std::uint32_t> prev(agents * n, kNone), next(agents * n, kNone);
  for (std::size_t a = 0; a < agents; ++a) {
    std::size_t last_k = n;
    for (std::size_t k = 0; k < n; ++k) {
      if (index[a * n + k] == kNone) continue;
      if (last_k < n) {
        prev[a * n + k] = index[a * n + last_k];
        next[a * n + last_k] = index[a * n + k];
      }
      last_k = k;
    }
  }
  const auto ann_tok = [&](std::uint32_t i) {
    return i == kNone ? std::string() : tok(TokenKind::sample_annotation, i);
  };
  for (std::size_t k = 0; k < n; ++k) {
    const std::string sample = sample_tok(k);
    for (std::size_t a = 0; a < agents; ++a) {
      const std::uint32_t i = index[a * n + k];
      if (i == kNone) continue;
      const Agent& agent = world.agents[a];
      const AgentFrame& f = agent.frames[k];
      auto& j = annotation_->element();
      j.raw("{\"token\": ").string(ann_tok(i)).raw(", \"sample_token\": ").string(sample);
      j.raw(", \"instance_token\": ").string(tok(TokenKind::instance, instance_of[a]));
      j.raw(", \"visibility_token\": ").string(kVisibilities[f.visibility - 1].token);
      j.raw(", \"attribute_tokens\": [");
      if (f.attribute != Attribute::none) {
        j.string(tokens_.make(TokenKind::attribute, 0, static_cast<std::size_t>(f.attribute) - 1));
      }
      j.raw("], \"translation\": ");
      numbers(j, {f.x, f.y, f.z});
      j.raw(", \"size\": ");
      numbers(j, {agent.size[0], agent.size[1], agent.size[2]});
      j.raw(", \"rotation\": ");
      z_rotation(j, f.yaw);
      j.raw(", \"prev\": ")
          .string(ann_tok(prev[a * n + k]))
          .raw(", \"next\": ")
          .string(ann_tok(next[a * n + k]));
      j.raw(", \"num_lidar_pts\": ").integer(f.lidar_pts);
      j.raw(", \"num_radar_pts\": ").integer(f.radar_pts).raw('}');
    }
  }
  instances_ += instance_count;
  annotations_ += next_index;
}

void DatabaseWriter::finish(const std::vector<LogInfo>& logs) {
  for (std::size_t c = 0; c < kNumCategories; ++c) {
    auto& j = open("category").element();
    j.raw("{\"token\": ").string(tokens_.make(TokenKind::category, 0, c));
    j.raw(", \"name\": ").string(kCategories[c].name);
    j.raw(", \"description\": ").string(kCategories[c].description).raw('}');
  }
  for (std::size_t a = 0; a < kNumAttributes; ++a) {
    auto& j = open("attribute").element();
    j.raw("{\"token\": ").string(tokens_.make(TokenKind::attribute, 0, a));
    j.raw(", \"name\": ").string(kAttributes[a].name);
    j.raw(", \"description\": ").string(kAttributes[a].description).raw('}');
  }
  for (const auto& v : kVisibilities) {
    auto& j = open("visibility").element();
    j.raw("{\"description\": ").string(v.description).raw(", \"token\": ").string(v.token);
    j.raw(", \"level\": ").string(v.level).raw('}');
  }
  for (std::size_t i = 0; i < kSensors.size(); ++i) {
    auto& j = open("sensor").element();
    j.raw("{\"token\": ").string(tokens_.make(TokenKind::sensor, 0, i));
    j.raw(", \"channel\": ")
        .string(kSensors[i].channel)
        .raw(", \"modality\": ")
        .string(kSensors[i].modality)
        .raw('}');
  }
  for (const auto& log : logs) {
    auto& j = open("log").element();
    j.raw("{\"token\": ").string(log.token).raw(", \"logfile\": ").string(log.logfile);
    j.raw(", \"vehicle\": ").string(log.vehicle).raw(", \"date_captured\": ").string(log.date_captured);
    j.raw(", \"location\": ").string(kLocations[log.location]).raw('}');
  }
  for (std::size_t m = 0; m < kLocations.size(); ++m) {
    const std::string token = tokens_.make(TokenKind::map, 0, m);
    const std::string filename = "maps/" + token + ".png";
    io::write_file_atomically(
        dataroot_ / filename,
        std::string_view(reinterpret_cast<const char*>(kMaskPng.data()), kMaskPng.size()));
    extra_bytes_ += kMaskPng.size();
    auto& j = open("map").element();
    j.raw("{\"category\": \"semantic_prior\", \"token\": ")
        .string(token)
        .raw(", \"filename\": ")
        .string(filename);
    j.raw(", \"log_tokens\": [");
    bool first = true;
    for (const auto& log : logs) {
      if (log.location != m) continue;
      if (!first) j.raw(", ");
      first = false;
      j.string(log.token);
    }
    j.raw("]}");
  }
  for (auto& f : files_) {
    f->json().raw("\n]\n");
    f->commit();
  }
}

std::uint64_t DatabaseWriter::bytes_written() const {
  std::uint64_t total = extra_bytes_;
  for (const auto& f : files_) total += f->bytes();
  return total;
}

}  // namespace scoretrack::sim
