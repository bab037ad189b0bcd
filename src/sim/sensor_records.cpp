// The full sensor set of one scene (simulate --trainval): a calibrated_sensor record per sensor, and
// every sensor's sample_data chain with an ego pose per record at the record's own time.
#include "database_writer.hpp"
#include "scoretrack/sim/categories.hpp"
#include "scoretrack/sim/portable_math.hpp"
#include "sensor_rig.hpp"

namespace scoretrack::sim {
namespace {

using Quaternion = std::array<double, 4>;  // w, x, y, z

Quaternion multiply(const Quaternion& a, const Quaternion& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

Quaternion about_z(double yaw) {
  return {pmath::cos(yaw / 2), 0.0, 0.0, pmath::sin(yaw / 2)};
}

void numbers(io::JsonWriter& j, const double* v, std::size_t n) {
  j.raw('[');
  for (std::size_t i = 0; i < n; ++i) {
    if (i) j.raw(", ");
    j.number(v[i]);
  }
  j.raw(']');
}

// Sensor frame of a camera: x right, y down, z along the view; this turns it into the ego frame's
// x forward, y left, z up for a camera looking forward.
constexpr Quaternion kCameraOptical = {0.5, -0.5, 0.5, -0.5};

struct FileKind {
  const char* fileformat;
  const char* extension;
  int width, height;
};

FileKind file_kind(Modality m) {
  switch (m) {
    case Modality::camera:
      return {"jpg", ".jpg", 1600, 900};
    case Modality::lidar:
      return {"pcd", ".pcd.bin", 0, 0};
    case Modality::radar:
      break;
  }
  return {"pcd", ".pcd", 0, 0};
}

}  // namespace

void DatabaseWriter::add_sensor_records(const SceneInfo& scene, const std::string& logfile,
                                        const SceneWorld& world, Rng& rng) {
  const std::size_t s = scene.index;
  const auto tok = [&](TokenKind kind, std::size_t index) { return tokens_.make(kind, s, index); };
  const auto& mounts = sensor_mounts();
  for (std::size_t sensor = 0; sensor < kSensors.size(); ++sensor) {
    const SensorMount& m = mounts[sensor];
    const std::string calibration = tok(TokenKind::calibrated_sensor, sensor);
    {
      // LIDAR_TOP keeps the world's calibration (the evaluation's geometry); the others get their
      // nominal mounting with mm / mrad scatter.
      const bool lidar = sensor == kLidarTopSensor;
      const double t[3] = {lidar ? world.lidar_translation[0] : m.translation[0] + 0.003 * rng.normal(),
                           lidar ? world.lidar_translation[1] : m.translation[1] + 0.003 * rng.normal(),
                           lidar ? world.lidar_translation[2] : m.translation[2] + 0.003 * rng.normal()};
      const double yaw = lidar ? world.lidar_yaw : m.yaw + 0.002 * rng.normal();
      Quaternion q = about_z(yaw);
      if (m.modality == Modality::camera) q = multiply(q, kCameraOptical);
      auto& j = calibrated_sensor_->element();
      j.raw("{\"token\": ").string(calibration);
      j.raw(", \"sensor_token\": ").string(tokens_.make(TokenKind::sensor, 0, sensor));
      j.raw(", \"translation\": ");
      numbers(j, t, 3);
      j.raw(", \"rotation\": ");
      numbers(j, q.data(), 4);
      j.raw(", \"camera_intrinsic\": ");
      if (m.modality == Modality::camera) {
        const double f = 1266.4 * (1.0 + 0.002 * rng.normal());
        const double cx = 816.3 + 2.0 * rng.normal(), cy = 491.5 + 2.0 * rng.normal();
        const double r0[3] = {f, 0.0, cx}, r1[3] = {0.0, f, cy}, r2[3] = {0.0, 0.0, 1.0};
        j.raw('[');
        numbers(j, r0, 3);
        j.raw(", ");
        numbers(j, r1, 3);
        j.raw(", ");
        numbers(j, r2, 3);
        j.raw("]}");
      } else {
        j.raw("[]}");
      }
    }

    const auto records = sensor_timeline(sensor, world.timestamps_us, rng);
    const FileKind kind = file_kind(m.modality);
    const std::string channel(kSensors[sensor].channel);
    // Record i of sensor k: index k << 24 | i (at most 2^24 records per sensor and scene).
    const auto index = [&](std::size_t i) { return (sensor << 24) | i; };
    const auto data_tok = [&](std::size_t i) { return tok(TokenKind::sample_data, index(i)); };
    std::string name;
    for (std::size_t i = 0; i < records.size(); ++i) {
      const SensorRecord& r = records[i];
      const std::string pose = tok(TokenKind::ego_pose, index(i));
      const EgoPose e = ego_pose_at(world, r.timestamp_us);
      {
        auto& j = ego_pose_->element();
        j.raw("{\"token\": ").string(pose).raw(", \"timestamp\": ").integer(r.timestamp_us);
        const Quaternion q = about_z(e.yaw);
        j.raw(", \"rotation\": ");
        numbers(j, q.data(), 4);
        const double t[3] = {e.x, e.y, 0.0};
        j.raw(", \"translation\": ");
        numbers(j, t, 3);
        j.raw('}');
      }
      name.assign(r.key_frame ? "samples/" : "sweeps/");
      name.append(channel).append("/").append(logfile).append("__").append(channel).append("__");
      name.append(std::to_string(r.timestamp_us)).append(kind.extension);
      auto& j = sample_data_->element();
      j.raw("{\"token\": ").string(data_tok(i));
      j.raw(", \"sample_token\": ").string(tok(TokenKind::sample, r.sample));
      j.raw(", \"ego_pose_token\": ").string(pose).raw(", \"calibrated_sensor_token\": ").string(calibration);
      j.raw(", \"timestamp\": ").integer(r.timestamp_us);
      j.raw(", \"fileformat\": ").string(kind.fileformat);
      j.raw(", \"is_key_frame\": ").raw(r.key_frame ? "true" : "false");
      j.raw(", \"height\": ").integer(kind.height).raw(", \"width\": ").integer(kind.width);
      j.raw(", \"filename\": ").string(name);
      j.raw(", \"prev\": ").string(i == 0 ? std::string() : data_tok(i - 1));
      j.raw(", \"next\": ").string(i + 1 == records.size() ? std::string() : data_tok(i + 1)).raw('}');
    }
  }
}

}  // namespace scoretrack::sim
