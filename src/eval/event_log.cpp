#include "scoretrack/eval/event_log.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/nan.hpp"
#include "scoretrack/eval/center_distance.hpp"
#include "scoretrack/eval/extra_metrics.hpp"
#include "scoretrack/eval/mot_accumulator.hpp"
#include "scoretrack/eval/python_json.hpp"

namespace scoretrack::eval {
namespace {

void append_xy(std::string& out, double x, double y) {
  out.push_back('[');
  out.append(python_float(x));
  out.append(", ");
  out.append(python_float(y));
  out.push_back(']');
}

// The footprint keys after a box's position: "<prefix>_wl": [width, length], "<prefix>_yaw": yaw.
void append_footprint(std::string& out, const char* prefix, const BoxFootprint& b) {
  out.append(", \"").append(prefix).append("_wl\": ");
  append_xy(out, b.width, b.length);
  out.append(", \"").append(prefix).append("_yaw\": ").append(python_float(b.yaw));
}

// One class of one scene at `threshold`, as ClassEvaluation::run matches it; events appended per frame.
void class_events(const SceneTracks& scene, ObjectClass cls, std::optional<double> threshold,
                  const EvalConfig& cfg, MotmetricsCompat compat, DistanceRounding rounding,
                  std::vector<std::string>& frame_events) {
  MotAccumulator acc(scene.num_gt_ids, compat);
  std::vector<std::int64_t> last_track(scene.num_gt_ids, -1);  // for the switch's previous track
  FrameEvents ev;
  std::vector<const TrackPoint*> g, p;
  std::vector<const BoxFootprint*> gfp, pfp;
  std::vector<std::uint32_t> gids, pids;
  std::vector<double> dist;
  const std::string name(class_name(cls));
  for (std::size_t f = 0; f < scene.gt.size(); ++f) {
    g.clear();
    p.clear();
    gfp.clear();
    pfp.clear();
    gids.clear();
    pids.clear();
    for (std::size_t k = 0; k < scene.gt[f].size(); ++k) {
      const TrackPoint& b = scene.gt[f][k];
      if (b.name == cls) {
        g.push_back(&b);
        gfp.push_back(&scene.gt_footprints[f][k]);
        gids.push_back(b.id);
      }
    }
    for (std::size_t k = 0; k < scene.pred[f].size(); ++k) {
      const TrackPoint& b = scene.pred[f][k];
      if (b.name == cls && (!threshold || b.score >= *threshold)) {
        p.push_back(&b);
        pfp.push_back(&scene.pred_footprints[f][k]);
        pids.push_back(b.id);
      }
    }
    const std::size_t n = g.size(), m = p.size();
    if (n == 0 && m == 0) continue;
    dist.resize(n * m);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < m; ++j) {
        const double d =
            center_distance(g[i]->x, g[i]->y, squared_norm(g[i]->x, g[i]->y), p[j]->x, p[j]->y,
                            squared_norm(p[j]->x, p[j]->y), product_rounding(rounding, n, m, i, j));
        dist[i * m + j] = d >= cfg.dist_th_tp ? kNaN : d;
      }
    acc.update(gids, pids, dist, ev);
    std::string& out = frame_events[f];
    const auto open_event = [&](const char* type) {
      out.append(out.empty() ? "\n        " : ",\n        ");
      out.append("{\"type\": \"").append(type).append("\", \"class\": \"").append(name).append("\"");
    };
    for (std::size_t i = 0; i < n; ++i) {
      const TrackPoint& gb = *g[i];
      const std::int32_t j = ev.gt_partner[i];
      if (ev.gt[i] == GtEvent::miss) {
        open_event("fn");
      } else {
        open_event(ev.gt[i] == GtEvent::match ? "match" : "switch");
      }
      out.append(", \"gt\": ");
      append_json_string(out, scene.gt_id_names[gb.id]);
      out.append(", \"gt_xy\": ");
      append_xy(out, gb.x, gb.y);
      append_footprint(out, "gt", *gfp[i]);
      if (j >= 0) {
        const TrackPoint& pb = *p[static_cast<std::size_t>(j)];
        out.append(", \"track\": ");
        append_json_string(out, scene.pred_id_names[pb.id]);
        out.append(", \"track_xy\": ");
        append_xy(out, pb.x, pb.y);
        append_footprint(out, "track", *pfp[static_cast<std::size_t>(j)]);
        out.append(", \"score\": ").append(python_float(pb.score));
        out.append(", \"distance\": ").append(python_float(ev.gt_distance[i]));
        if (ev.gt[i] == GtEvent::switch_ && last_track[gb.id] >= 0) {
          out.append(", \"previous_track\": ");
          append_json_string(out, scene.pred_id_names[static_cast<std::size_t>(last_track[gb.id])]);
        }
        last_track[gb.id] = pb.id;
      }
      out.push_back('}');
    }
    for (std::size_t j = 0; j < m; ++j) {
      if (ev.hyp_event[j] != 0) continue;
      open_event("fp");
      out.append(", \"track\": ");
      append_json_string(out, scene.pred_id_names[p[j]->id]);
      out.append(", \"track_xy\": ");
      append_xy(out, p[j]->x, p[j]->y);
      append_footprint(out, "track", *pfp[j]);
      out.append(", \"score\": ").append(python_float(p[j]->score));
      out.push_back('}');
    }
  }
}

}  // namespace

std::string event_log_json(const GroundTruth& gt, const std::vector<SceneTracks>& scenes,
                           const EvalResult& result, const EvalConfig& cfg, const EventLogRequest& request) {
  if (scenes.size() != gt.scenes.size()) throw Error("event log: scene tracks do not match the ground truth");
  std::array<bool, kNumTrackingClasses> evaluated{};
  std::array<std::optional<double>, kNumTrackingClasses> thresholds{};
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    const auto& mota = result.details[c][Metric::mota];
    evaluated[c] = std::any_of(mota.begin(), mota.end(), [](double v) { return !std::isnan(v); });
    if (evaluated[c]) thresholds[c] = mota_threshold(result.details[c]);
  }
  std::string out = "{\n  \"format\": \"scoretrack-events/2\",\n  \"motmetrics_compat\": ";
  out.append(request.compat == MotmetricsCompat::v1_4 ? "\"1.4\"" : "\"1.1\"");
  out.append(",\n  \"dist_th_tp\": ").append(python_float(cfg.dist_th_tp));
  out.append(",\n  \"classes\": {");
  bool first = true;
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    if (!evaluated[c]) continue;
    out.append(first ? "\n    " : ",\n    ");
    first = false;
    append_json_string(out, kClassNames[c]);
    out.append(": {\"threshold\": ");
    out.append(thresholds[c] ? python_float(*thresholds[c]) : "null");
    out.append(", \"range\": ").append(python_float(cfg.class_range[c])).append("}");
  }
  out.append("\n  },\n  \"scenes\": [");
  bool first_scene = true;
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    const SceneTracks& st = scenes[s];
    if (!request.scenes.empty() &&
        std::find(request.scenes.begin(), request.scenes.end(), st.name) == request.scenes.end())
      continue;
    if (st.gt_id_names.size() != st.num_gt_ids || st.pred_id_names.size() != st.num_pred_ids ||
        st.gt_footprints.size() != st.gt.size() || st.pred_footprints.size() != st.pred.size())
      throw Error("event log: scene tracks were built without the event details");
    std::vector<std::string> frame_events(st.gt.size());
    for (std::size_t c = 0; c < kNumTrackingClasses; ++c)
      if (evaluated[c])
        class_events(st, static_cast<ObjectClass>(c), thresholds[c], cfg, request.compat, request.rounding,
                     frame_events);
    out.append(first_scene ? "\n    {" : ",\n    {");
    first_scene = false;
    out.append("\"name\": ");
    append_json_string(out, st.name);
    out.append(", \"token\": ");
    append_json_string(out, st.token);
    out.append(", \"frames\": [");
    const GtScene& gs = gt.scenes[s];
    for (std::size_t f = 0; f < st.gt.size(); ++f) {
      out.append(f ? ",\n      {" : "\n      {");
      out.append("\"index\": ").append(std::to_string(f));
      out.append(", \"sample_token\": ");
      append_json_string(out, gs.samples[f].token);
      out.append(", \"timestamp\": ").append(std::to_string(st.timestamps[f]));
      out.append(", \"ego_xy\": ");
      append_xy(out, gs.samples[f].ego_translation[0], gs.samples[f].ego_translation[1]);
      out.append(", \"events\": [").append(frame_events[f]);
      out.append(frame_events[f].empty() ? "]}" : "\n      ]}");
    }
    out.append("\n    ]}");
  }
  out.append("\n  ]\n}\n");
  return out;
}

}  // namespace scoretrack::eval
