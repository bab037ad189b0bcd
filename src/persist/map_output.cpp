#include "scoretrack/persist/map_output.hpp"

#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/io/json_writer.hpp"

namespace scoretrack::persist {
namespace {

void vec3(io::JsonWriter& w, const Eigen::Vector3d& v) {
  w.raw('[').number(v.x()).raw(", ").number(v.y()).raw(", ").number(v.z()).raw(']');
}

void box(io::JsonWriter& w, const ImageBox& b) {
  w.raw('[').number(b.x1).raw(", ").number(b.y1).raw(", ").number(b.x2).raw(", ").number(b.y2).raw(']');
}

std::int64_t as_int(std::size_t v) {
  return static_cast<std::int64_t>(v);
}

}  // namespace

std::vector<SequenceResult> build_object_maps(const std::vector<OisSequence>& sequences,
                                              const OisConfig& config) {
  std::vector<SequenceResult> out;
  out.reserve(sequences.size());
  for (const auto& seq : sequences) {
    ObjectMap map(config);
    SequenceResult r;
    r.name = seq.name;
    r.log.reserve(seq.frames.size());
    for (std::size_t f = 0; f < seq.frames.size(); ++f) r.log.push_back(map.integrate(seq.frames[f], f));
    r.objects = map.live_objects();
    out.push_back(std::move(r));
  }
  return out;
}

std::string object_map_json(const std::vector<SequenceResult>& results, const OisConfig& config) {
  std::string out;
  io::JsonWriter w([&](std::string_view s) { out.append(s); });
  w.raw("{\n  \"config\": ").raw(ois_config_json(config)).raw(",\n  \"sequences\": [");
  for (std::size_t s = 0; s < results.size(); ++s) {
    w.raw(s ? ",\n    {" : "\n    {").raw("\"name\": ").string(results[s].name).raw(", \"objects\": [");
    const auto& objects = results[s].objects;
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const ObjectRecord& o = objects[i];
      w.raw(i ? ",\n      {" : "\n      {");
      w.raw("\"id\": ").integer(o.id).raw(", \"label\": ").string(o.label);
      w.raw(", \"s_obj\": ").number(o.s_obj).raw(", \"s_poc\": ").number(o.s_poc);
      w.raw(", \"mean_depth\": ").number(o.mean_depth);
      w.raw(", \"position\": ");
      vec3(w, o.world.center);
      w.raw(", \"extent\": ");
      vec3(w, o.world.extent);
      w.raw(", \"box\": ");
      box(w, o.box);
      w.raw(", \"frames_seen\": ").integer(as_int(o.frames_seen));
      w.raw(", \"first_seen_frame\": ").integer(as_int(o.first_seen_frame));
      w.raw(", \"last_seen_frame\": ").integer(as_int(o.last_seen_frame));
      w.raw(", \"last_update_frame\": ").integer(as_int(o.last_update_frame));
      w.raw(", \"last_update_timestamp\": ").number(o.last_update_timestamp);
      w.raw(", \"latest_label\": ").string(o.latest_label).raw('}');
    }
    w.raw(objects.empty() ? "]}" : "\n    ]}");
  }
  w.raw(results.empty() ? "]\n}\n" : "\n  ]\n}\n");
  w.flush();
  return out;
}

std::string association_log_json(const std::vector<SequenceResult>& results) {
  std::string out;
  io::JsonWriter w([&](std::string_view s) { out.append(s); });
  w.raw("{\"sequences\": [");
  for (std::size_t s = 0; s < results.size(); ++s) {
    w.raw(s ? ",\n {" : "\n {").raw("\"name\": ").string(results[s].name).raw(", \"frames\": [");
    const auto& log = results[s].log;
    for (std::size_t f = 0; f < log.size(); ++f) {
      w.raw(f ? ",\n  {" : "\n  {").raw("\"frame\": ").integer(as_int(log[f].frame));
      w.raw(", \"timestamp\": ").number(log[f].timestamp).raw(", \"associations\": [");
      const auto& as = log[f].associations;
      for (std::size_t i = 0; i < as.size(); ++i) {
        const Association& a = as[i];
        w.raw(i ? ", {" : "{").raw("\"detection\": ").integer(as_int(a.detection));
        w.raw(", \"object\": ").integer(a.object).raw(", \"action\": ").string(to_string(a.action));
        w.raw(", \"iou\": ").number(a.iou).raw(", \"s_obj\": ").number(a.s_obj);
        w.raw(", \"candidates\": ").integer(as_int(a.candidates));
        w.raw(", \"projected\": ").integer(as_int(a.projected));
        if (a.gate_3d) w.raw(", \"gate_3d\": true");
        w.raw('}');
      }
      w.raw(']');
      // Only with merge_overlapping: the merges made in this frame.
      if (!log[f].merges.empty()) {
        w.raw(", \"merges\": [");
        for (std::size_t i = 0; i < log[f].merges.size(); ++i) {
          const Merge& m = log[f].merges[i];
          w.raw(i ? ", {" : "{").raw("\"detection\": ").integer(as_int(m.detection));
          w.raw(", \"absorbed\": ").integer(m.absorbed).raw(", \"into\": ").integer(m.into);
          w.raw(", \"iou_3d\": ").number(m.iou_3d).raw('}');
        }
        w.raw(']');
      }
      w.raw('}');
    }
    w.raw(log.empty() ? "]}" : "\n ]}");
  }
  w.raw(results.empty() ? "]}\n" : "\n]}\n");
  w.flush();
  return out;
}

void write_object_map(const std::filesystem::path& path, const std::vector<SequenceResult>& results,
                      const OisConfig& config) {
  io::write_file_atomically(path, object_map_json(results, config));
}

void write_association_log(const std::filesystem::path& path, const std::vector<SequenceResult>& results) {
  io::write_file_atomically(path, association_log_json(results));
}

}  // namespace scoretrack::persist
