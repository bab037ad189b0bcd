#include "scoretrack/persist/label_consistency.hpp"
#include "scoretrack/core/excerpt.hpp"

#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "json_fields.hpp"
#include "scoretrack/core/input_file.hpp"
#include "scoretrack/io/json_writer.hpp"
#include "scoretrack/persist/object_map.hpp"

namespace scoretrack::persist {
namespace {

using detail::FieldReader;
using nlohmann::json;

GroundTruthSequence read_truth_sequence(const json& seq, const std::string& name, const FieldReader& at) {
  GroundTruthSequence out;
  out.name = name;
  std::map<std::string, std::size_t> index;
  const json& objects = at.array(at.field(seq, "objects"), "objects", 0);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const FieldReader o = at.at("object " + std::to_string(i));
    GroundTruthObject g;
    g.id = o.string(o.field(objects[i], "id"), "id");
    g.label = o.string(o.field(objects[i], "label"), "label");
    g.position = o.vector3(o.field(objects[i], "position"), "position");
    if (g.id.empty() || g.label.empty()) o.fail("id and label must not be empty");
    if (!index.emplace(g.id, i).second) o.fail("duplicate object id '" + excerpt(g.id) + "'");
    out.objects.push_back(std::move(g));
  }
  const json& frames = at.array(at.field(seq, "frames"), "frames", 0);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const FieldReader fa = at.at("frame " + std::to_string(f));
    const json& visible = fa.array(fa.field(frames[f], "visible"), "visible", 0);
    GroundTruthFrame frame;
    std::vector<VisibleObject>& v = frame.visible;
    std::set<std::size_t> seen;
    for (std::size_t j = 0; j < visible.size(); ++j) {
      const FieldReader va = fa.at("visible " + std::to_string(j));
      const std::string id = va.string(va.field(visible[j], "object"), "object");
      const auto it = index.find(id);
      if (it == index.end()) va.fail("unknown object id '" + excerpt(id) + "'");
      if (!seen.insert(it->second).second) va.fail("object '" + excerpt(id) + "' listed twice");
      const double distance = va.number(va.field(visible[j], "distance"), "distance");
      if (distance < 0.0) va.fail("distance: must be >= 0");
      v.push_back({it->second, distance});
    }
    const json& dets = fa.array(fa.field(frames[f], "detections"), "detections", 0);
    for (std::size_t j = 0; j < dets.size(); ++j) {
      if (dets[j].is_null()) {
        frame.detection_of.push_back(-1);
        continue;
      }
      const FieldReader da = fa.at("detection " + std::to_string(j));
      const std::string id = da.string(dets[j], "object");
      const auto it = index.find(id);
      if (it == index.end()) da.fail("unknown object id '" + excerpt(id) + "'");
      frame.detection_of.push_back(static_cast<std::ptrdiff_t>(it->second));
    }
    out.frames.push_back(std::move(frame));
  }
  return out;
}

void add(ConsistencyCounts& c, bool detected, bool ois, bool baseline) {
  ++c.frames;
  c.detected += detected;
  c.ois_correct += ois;
  c.baseline_correct += baseline;
}

void counts_json(io::JsonWriter& w, const ConsistencyCounts& c) {
  w.raw("{\"frames\": ").integer(static_cast<std::int64_t>(c.frames));
  w.raw(", \"detected\": ").integer(static_cast<std::int64_t>(c.detected));
  w.raw(", \"ois_correct\": ").integer(static_cast<std::int64_t>(c.ois_correct));
  w.raw(", \"baseline_correct\": ").integer(static_cast<std::int64_t>(c.baseline_correct));
  w.raw(", \"ois_consistency\": ");
  c.frames ? w.number(c.ois_share()) : w.raw("null");
  w.raw(", \"baseline_consistency\": ");
  c.frames ? w.number(c.baseline_share()) : w.raw("null");
  w.raw('}');
}

void purity_json(io::JsonWriter& w, const PurityCounts& c) {
  const auto n = [](std::size_t v) { return static_cast<std::int64_t>(v); };
  w.raw("{\"true_objects\": ").integer(n(c.true_objects));
  w.raw(", \"map_objects\": ").integer(n(c.map_objects));
  w.raw(", \"attributed\": ").integer(n(c.attributed));
  w.raw(", \"exactly_one\": ").integer(n(c.exactly_one));
  w.raw(", \"duplicates\": ").integer(n(c.duplicates));
  w.raw(", \"false_positives\": ").integer(n(c.false_positives));
  w.raw(", \"missing\": ").integer(n(c.missing));
  w.raw(", \"purity\": ");
  c.true_objects ? w.number(c.purity()) : w.raw("null");
  w.raw(", \"map_objects_per_true_object\": ");
  c.true_objects ? w.number(c.objects_per_true_object()) : w.raw("null");
  w.raw('}');
}

void bins_json(io::JsonWriter& w, const std::vector<double>& edges,
               const std::vector<ConsistencyCounts>& bins) {
  w.raw('[');
  for (std::size_t b = 0; b < bins.size(); ++b) {
    w.raw(b ? ",\n    {" : "\n    {")
        .raw("\"from\": ")
        .number(edges[b])
        .raw(", \"to\": ")
        .number(edges[b + 1]);
    w.raw(", \"counts\": ");
    counts_json(w, bins[b]);
    w.raw('}');
  }
  w.raw(']');
}

}  // namespace

std::vector<GroundTruthSequence> parse_ois_ground_truth(const std::string& text, const std::string& file) {
  const json doc = detail::parse_json_text(text, file);
  const FieldReader top(file, "");
  if (!doc.is_object()) top.fail("the top level must be a JSON object");
  std::vector<GroundTruthSequence> out;
  const json& sequences = top.array(top.field(doc, "sequences"), "sequences", 0);
  std::set<std::string> names;
  for (std::size_t s = 0; s < sequences.size(); ++s) {
    const FieldReader at = top.at("sequence " + std::to_string(s));
    const std::string name = at.string(at.field(sequences[s], "name"), "name");
    if (!names.insert(name).second) at.fail("duplicate sequence name '" + excerpt(name) + "'");
    out.push_back(read_truth_sequence(sequences[s], name, top.at("sequence " + in_quotes(name))));
  }
  return out;
}

std::vector<GroundTruthSequence> read_ois_ground_truth(const std::filesystem::path& path) {
  return parse_ois_ground_truth(read_input_file(path), path.string());
}

void validate(const ConsistencyOptions& options) {
  const auto& edges = options.bin_edges;
  if (edges.size() < 2) throw ConfigError("distance bins: need at least two edges");
  for (std::size_t i = 0; i + 1 < edges.size(); ++i)
    if (!(edges[i] < edges[i + 1]) || !std::isfinite(edges[i + 1]) || !std::isfinite(edges[i]))
      throw ConfigError("distance bins: edges must be finite and increasing");
}

ConsistencyReport evaluate_label_consistency(const std::vector<OisSequence>& input,
                                             const std::vector<GroundTruthSequence>& truth,
                                             const OisConfig& config, const ConsistencyOptions& options,
                                             const std::string& truth_file) {
  validate(options);
  const auto& edges = options.bin_edges;

  ConsistencyReport report;
  report.bin_edges = edges;
  report.bins.resize(edges.size() - 1);
  for (const auto& gt : truth) {
    bool found = false;
    for (const auto& seq : input) found |= seq.name == gt.name;
    if (!found) throw InputError(truth_file, "sequence '" + excerpt(gt.name) + "'", "not in the input file");
  }
  for (const auto& seq : input) {
    const GroundTruthSequence* gt = nullptr;
    for (const auto& g : truth)
      if (g.name == seq.name) gt = &g;
    if (!gt)
      throw InputError(truth_file, "sequence '" + excerpt(seq.name) + "'",
                       "no ground truth for this input sequence");
    if (gt->frames.size() != seq.frames.size())
      throw InputError(
          truth_file, "sequence '" + excerpt(seq.name) + "'",
          std::to_string(gt->frames.size()) + " frames, the input has " + std::to_string(seq.frames.size()));
    ConsistencyReport::PerSequence per{seq.name, std::vector<ConsistencyCounts>(edges.size() - 1), {}, {}};
    ObjectMap map(config);
    PurityCounter purity;
    struct Latest {
      bool seen = false;
      std::uint32_t record = 0;
      std::string label;
    };
    std::vector<Latest> latest(gt->objects.size());
    for (std::size_t f = 0; f < seq.frames.size(); ++f) {
      const GroundTruthFrame& gf = gt->frames[f];
      if (gf.detection_of.size() != seq.frames[f].detections.size())
        throw InputError(truth_file, "sequence " + in_quotes(seq.name) + " frame " + std::to_string(f),
                         std::to_string(gf.detection_of.size()) + " detection links, the input frame has " +
                             std::to_string(seq.frames[f].detections.size()) + " detections");
      const FrameAssociations log = map.integrate(seq.frames[f], f);
      purity.add_frame(log, gf.detection_of);
      for (const Association& a : log.associations) {
        const std::ptrdiff_t o = gf.detection_of[a.detection];
        if (o < 0) continue;
        latest[o] = {true, a.object, seq.frames[f].detections[a.detection].label};
      }
      for (const VisibleObject& v : gf.visible) {
        const std::string& truth_label = gt->objects[v.object].label;
        const Latest& l = latest[v.object];
        // The record may have been merged into another since: the map entry is where it lives now.
        const bool ois = l.seen && map.objects()[map.resolve(l.record)].label == truth_label;
        const bool baseline = l.seen && l.label == truth_label;
        add(report.all, l.seen, ois, baseline);
        add(per.all, l.seen, ois, baseline);
        for (std::size_t b = 0; b + 1 < edges.size(); ++b) {
          if (v.distance >= edges[b] && v.distance < edges[b + 1]) {
            add(report.bins[b], l.seen, ois, baseline);
            add(per.bins[b], l.seen, ois, baseline);
          }
        }
      }
    }
    per.purity = purity.finish(map.live_ids());
    report.purity += per.purity;
    report.sequences.push_back(std::move(per));
  }
  return report;
}

std::string format_consistency_table(const ConsistencyReport& report) {
  std::string out;
  char line[160];
  const auto row = [&](const char* range, const ConsistencyCounts& c) {
    if (c.frames == 0) {
      std::snprintf(line, sizeof line, "%-14s %8zu %9s %9s %9s\n", range, c.frames, "-", "-", "-");
    } else {
      std::snprintf(line, sizeof line, "%-14s %8zu %8.1f%% %8.1f%% %8.1f%%\n", range, c.frames,
                    100.0 * double(c.detected) / double(c.frames), 100.0 * c.ois_share(),
                    100.0 * c.baseline_share());
    }
    out += line;
  };
  std::snprintf(line, sizeof line, "%-14s %8s %9s %9s %9s\n", "distance (m)", "frames", "detected", "OIS",
                "baseline");
  out += line;
  for (std::size_t b = 0; b < report.bins.size(); ++b) {
    char range[40];
    std::snprintf(range, sizeof range, "%.2f-%.2f", report.bin_edges[b], report.bin_edges[b + 1]);
    row(range, report.bins[b]);
  }
  row("all", report.all);
  // Per sequence: OIS / baseline share per bin, so the set-ups (e.g. approach headings) can be told apart.
  if (report.sequences.size() > 1) {
    out += "\nper sequence, OIS / baseline (%) per distance bin:\n";
    std::snprintf(line, sizeof line, "%-20s", "sequence");
    out += line;
    for (std::size_t b = 0; b < report.bins.size(); ++b) {
      char range[40];
      std::snprintf(range, sizeof range, "%.2f-%.2f", report.bin_edges[b], report.bin_edges[b + 1]);
      std::snprintf(line, sizeof line, " %11s", range);
      out += line;
    }
    std::snprintf(line, sizeof line, " %11s\n", "all");
    out += line;
    const auto cell = [&](const ConsistencyCounts& c) {
      if (c.frames == 0) {
        std::snprintf(line, sizeof line, " %11s", "-");
      } else {
        std::snprintf(line, sizeof line, " %5.0f/%-5.0f", 100.0 * c.ois_share(), 100.0 * c.baseline_share());
      }
      out += line;
    };
    for (const auto& seq : report.sequences) {
      std::snprintf(line, sizeof line, "%-20.20s", seq.name.c_str());
      out += line;
      for (const auto& c : seq.bins) cell(c);
      cell(seq.all);
      out += '\n';
    }
  }
  // Map purity: how many map objects each true object became.
  out +=
      "\nmap purity (final maps; a map object belongs to the true object most of its detections are of):\n";
  std::snprintf(line, sizeof line, "%-20s %6s %6s %9s %8s %6s %6s %6s %8s\n", "sequence", "true", "map",
                "per true", "exactly1", "dup", "fp", "miss", "purity");
  out += line;
  const auto purity_row = [&](const std::string& name, const PurityCounts& c) {
    if (c.true_objects == 0) {
      std::snprintf(line, sizeof line, "%-20.20s %6zu %6zu %9s %8zu %6zu %6zu %6zu %8s\n", name.c_str(),
                    c.true_objects, c.map_objects, "-", c.exactly_one, c.duplicates, c.false_positives,
                    c.missing, "-");
    } else {
      std::snprintf(line, sizeof line, "%-20.20s %6zu %6zu %9.2f %8zu %6zu %6zu %6zu %7.1f%%\n", name.c_str(),
                    c.true_objects, c.map_objects, c.objects_per_true_object(), c.exactly_one, c.duplicates,
                    c.false_positives, c.missing, 100.0 * c.purity());
    }
    out += line;
  };
  for (const auto& seq : report.sequences) purity_row(seq.name, seq.purity);
  purity_row("all", report.purity);
  return out;
}

std::string consistency_report_json(const ConsistencyReport& report) {
  std::string out;
  io::JsonWriter w([&](std::string_view s) { out.append(s); });
  w.raw("{\n  \"all\": ");
  counts_json(w, report.all);
  w.raw(",\n  \"purity\": ");
  purity_json(w, report.purity);
  w.raw(",\n  \"bins\": ");
  bins_json(w, report.bin_edges, report.bins);
  w.raw(",\n  \"sequences\": [");
  for (std::size_t s = 0; s < report.sequences.size(); ++s) {
    const auto& seq = report.sequences[s];
    w.raw(s ? ",\n   {" : "\n   {").raw("\"name\": ").string(seq.name).raw(", \"all\": ");
    counts_json(w, seq.all);
    w.raw(", \"purity\": ");
    purity_json(w, seq.purity);
    w.raw(", \"bins\": ");
    bins_json(w, report.bin_edges, seq.bins);
    w.raw('}');
  }
  w.raw("\n  ]\n}\n");
  w.flush();
  return out;
}

}  // namespace scoretrack::persist
