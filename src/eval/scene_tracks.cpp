#include "scoretrack/eval/scene_tracks.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <unordered_map>

#include "parallel_for.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/eval/numpy_compat.hpp"

namespace scoretrack::eval {
namespace {

// A box on its way through the pipeline (what interpolation and the metrics need).
struct WorkBox {
  double x, y, score;
  std::uint32_t id;
  ObjectClass name;
};

using Rotation = std::array<std::array<double, 3>, 3>;

// pyquaternion's rotation_matrix: normalise, then the 3x3 block of Q(q) * Qbar(q)^T.
Rotation rotation_matrix(Quat q) {
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (norm > 0 && std::fabs(norm - 1.0) > 1e-14) {
    for (double& c : q) c /= norm;
  }
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double Q[4][4] = {{w, -x, -y, -z}, {x, w, -z, y}, {y, z, w, -x}, {z, -y, x, w}};
  const double B[4][4] = {{w, -x, -y, -z}, {x, w, z, -y}, {y, -z, w, x}, {z, y, -x, w}};
  Rotation r{};
  for (int i = 1; i < 4; ++i)
    for (int j = 1; j < 4; ++j) {
      double s = 0.0;
      for (int k = 0; k < 4; ++k) s += Q[i][k] * B[j][k];
      r[i - 1][j - 1] = s;
    }
  return r;
}

Vec3 corner(const Rotation& r, const Vec3& c, double lx, double ly, double lz) {
  Vec3 out;
  for (int i = 0; i < 3; ++i) out[i] = r[i][0] * lx + r[i][1] * ly + r[i][2] * lz + c[i];
  return out;
}

double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3 sub(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

// Interns strings to dense ids in order of first appearance.
class Interner {
 public:
  std::uint32_t id(std::string_view s) {
    const auto [it, inserted] = map_.try_emplace(std::string(s), static_cast<std::uint32_t>(map_.size()));
    return it->second;
  }
  std::uint32_t size() const { return static_cast<std::uint32_t>(map_.size()); }
  std::vector<std::string> names() const {
    std::vector<std::string> out(map_.size());
    for (const auto& [name, id] : map_) out[id] = name;
    return out;
  }

 private:
  std::unordered_map<std::string, std::uint32_t> map_;
};

bool in_range(const Vec3& t, const Vec3& ego, ObjectClass c, const EvalConfig& cfg) {
  const double ex = t[0] - ego[0];
  const double ey = t[1] - ego[1];
  const double dist = std::sqrt(0.0 + ex * ex + ey * ey);
  return dist < cfg.class_range[class_index(c)];
}

bool in_any_rack(const Vec3& t, ObjectClass c, const std::vector<RackBox>& racks) {
  if (c != ObjectClass::bicycle && c != ObjectClass::motorcycle) return false;
  for (const auto& r : racks) {
    if (point_in_box(t, r.translation, r.size, r.rotation)) return true;
  }
  return false;
}

// The devkit's interpolate_tracks on one scene: frames[t] gets, appended at its end, a box for every
// id whose span covers t without a box at t. The right weight is (t_R - t) / (t_R - t_L), as written
// in the devkit (mirrored for holes longer than one frame).
void interpolate(std::vector<std::vector<WorkBox>>& frames, const std::vector<std::int64_t>& ts) {
  struct Entry {
    std::size_t frame;
    WorkBox box;
  };
  std::vector<std::vector<Entry>> by_id;  // in order of first appearance
  std::unordered_map<std::uint32_t, std::size_t> slot;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    for (const auto& b : frames[f]) {
      const auto [it, inserted] = slot.try_emplace(b.id, by_id.size());
      if (inserted) by_id.emplace_back();
      by_id[it->second].push_back({f, b});
    }
  }
  // Loop order of the devkit: timestamps outer, ids inner; collecting per frame keeps that order.
  std::vector<std::vector<WorkBox>> added(frames.size());
  for (const auto& entries : by_id) {
    const std::size_t first = entries.front().frame, last = entries.back().frame;
    std::size_t k = 0;  // first entry with frame > t
    for (std::size_t t = first; t <= last; ++t) {
      while (k < entries.size() && entries[k].frame <= t) ++k;
      if (entries[k - 1].frame == t) continue;
      const Entry& right = entries[k];
      const Entry& left = entries[k - 1];
      const double tr = static_cast<double>(ts[right.frame] - ts[t]);
      const double span = static_cast<double>(ts[right.frame] - ts[left.frame]);
      const double r = tr / span;
      WorkBox nb;
      nb.x = (1.0 - r) * left.box.x + r * right.box.x;
      nb.y = (1.0 - r) * left.box.y + r * right.box.y;
      nb.score = (1.0 - r) * left.box.score + r * right.box.score;
      nb.id = right.box.id;
      nb.name = right.box.name;
      added[t].push_back(nb);
    }
  }
  for (std::size_t f = 0; f < frames.size(); ++f) {
    frames[f].insert(frames[f].end(), added[f].begin(), added[f].end());
  }
}

std::vector<std::vector<TrackPoint>> to_points(const std::vector<std::vector<WorkBox>>& frames) {
  std::vector<std::vector<TrackPoint>> out(frames.size());
  for (std::size_t f = 0; f < frames.size(); ++f) {
    out[f].reserve(frames[f].size());
    for (const auto& b : frames[f]) out[f].push_back({b.x, b.y, b.score, b.id, b.name});
  }
  return out;
}

}  // namespace

bool point_in_box(const Vec3& point, const Vec3& center, const Vec3& size_wlh, const Quat& rotation) {
  const Rotation r = rotation_matrix(rotation);
  const double w = size_wlh[0] / 2, l = size_wlh[1] / 2, h = size_wlh[2] / 2;
  const Vec3 p1 = corner(r, center, l, w, h);
  const Vec3 px = corner(r, center, -l, w, h);
  const Vec3 py = corner(r, center, l, -w, h);
  const Vec3 pz = corner(r, center, l, w, -h);
  const Vec3 i = sub(px, p1), j = sub(py, p1), k = sub(pz, p1), v = sub(point, p1);
  const double iv = dot(i, v), jv = dot(j, v), kv = dot(k, v);
  return 0 <= iv && iv <= dot(i, i) && 0 <= jv && jv <= dot(j, j) && 0 <= kv && kv <= dot(k, k);
}

namespace {

void add_counts(FilterCounts& into, const FilterCounts& c) {
  into.total += c.total;
  into.after_range += c.after_range;
  into.after_points += c.after_points;
  into.after_racks += c.after_racks;
  into.after_interpolation += c.after_interpolation;
}

SceneTracks build_one_scene(const GtScene& scene, const TrackingResults& results, const EvalConfig& cfg,
                            FilterCounts& gc, FilterCounts& pc, bool keep_id_names) {
  static const std::vector<TrackBox> kNoBoxes;
  SceneTracks st;
  st.token = scene.token;
  st.name = scene.name;
  const std::size_t nf = scene.samples.size();
  st.timestamps.resize(nf);
  std::vector<std::vector<WorkBox>> gframes(nf), pframes(nf);
  Interner gt_ids, pred_ids;
  for (std::size_t f = 0; f < nf; ++f) {
    const GtSample& s = scene.samples[f];
    st.timestamps[f] = s.timestamp;
    if (f > 0 && !(s.timestamp > st.timestamps[f - 1])) {
      throw InputError("sample.json", "sample " + excerpt(s.token),
                       "timestamps do not increase along the scene's chain");
    }
    for (const GtBox& b : s.boxes) {
      ++gc.total;
      if (!in_range(b.translation, s.ego_translation, b.name, cfg)) continue;
      ++gc.after_range;
      if (b.num_pts == 0) continue;
      ++gc.after_points;
      if (in_any_rack(b.translation, b.name, s.racks)) continue;
      ++gc.after_racks;
      gframes[f].push_back({b.translation[0], b.translation[1], -1.0, gt_ids.id(b.instance_token), b.name});
    }
    const auto it = results.samples.find(s.token);
    const auto& preds = it == results.samples.end() ? kNoBoxes : it->second;
    pframes[f].reserve(preds.size());
    for (const TrackBox& b : preds) {
      ++pc.total;
      if (!in_range(b.translation, s.ego_translation, b.name, cfg)) continue;
      ++pc.after_range;
      if (b.num_pts == 0) continue;
      ++pc.after_points;
      if (in_any_rack(b.translation, b.name, s.racks)) continue;
      ++pc.after_racks;
      pframes[f].push_back({b.translation[0], b.translation[1], b.score, pred_ids.id(b.tracking_id), b.name});
    }
  }
  // Track scores: numpy mean of each id's surviving boxes in the scene (regardless of class).
  {
    std::vector<std::vector<double>> per_id(pred_ids.size());
    for (const auto& fr : pframes)
      for (const auto& b : fr) per_id[b.id].push_back(b.score);
    std::vector<double> mean(per_id.size());
    for (std::size_t k = 0; k < per_id.size(); ++k) mean[k] = numpy::mean(per_id[k]);
    for (auto& fr : pframes)
      for (auto& b : fr) b.score = mean[b.id];
  }
  interpolate(gframes, st.timestamps);
  interpolate(pframes, st.timestamps);
  for (const auto& fr : gframes) gc.after_interpolation += fr.size();
  for (const auto& fr : pframes) pc.after_interpolation += fr.size();
  st.gt = to_points(gframes);
  st.pred = to_points(pframes);
  st.num_gt_ids = gt_ids.size();
  st.num_pred_ids = pred_ids.size();
  if (keep_id_names) {
    st.gt_id_names = gt_ids.names();
    st.pred_id_names = pred_ids.names();
  }
  return st;
}

}  // namespace

std::vector<SceneTracks> build_scene_tracks(const GroundTruth& gt, const TrackingResults& results,
                                            const EvalConfig& cfg, FilterCounts* gt_counts,
                                            FilterCounts* pred_counts, unsigned threads, bool keep_id_names) {
  const std::size_t n = gt.scenes.size();
  std::vector<SceneTracks> out(n);
  std::vector<FilterCounts> gcs(n), pcs(n);
  parallel_for(n, threads, [&](std::size_t i) {
    out[i] = build_one_scene(gt.scenes[i], results, cfg, gcs[i], pcs[i], keep_id_names);
  });
  FilterCounts gc, pc;
  for (std::size_t i = 0; i < n; ++i) {
    add_counts(gc, gcs[i]);
    add_counts(pc, pcs[i]);
  }
  if (gt_counts) *gt_counts = gc;
  if (pred_counts) *pred_counts = pc;
  return out;
}

}  // namespace scoretrack::eval
