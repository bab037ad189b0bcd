#include "scoretrack/eval/scene_tracks.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <span>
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
    // Looked up by view: a token's string is built only the first time it is seen.
    if (const auto it = map_.find(s); it != map_.end()) return it->second;
    return map_.emplace(std::string(s), static_cast<std::uint32_t>(map_.size())).first->second;
  }
  std::uint32_t size() const { return static_cast<std::uint32_t>(map_.size()); }
  std::vector<std::string> names() const {
    std::vector<std::string> out(map_.size());
    for (const auto& [name, id] : map_) out[id] = name;
    return out;
  }

 private:
  struct Hash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  std::unordered_map<std::string, std::uint32_t, Hash, std::equal_to<>> map_;
};

// Where each id's boxes start in one array holding them grouped by id, in frame order within a group
// (a counting sort on the dense ids: one allocation rather than a vector per id). Group k is
// [starts[k], starts[k + 1]).
std::vector<std::size_t> group_starts(const std::vector<std::vector<WorkBox>>& frames,
                                      std::uint32_t num_ids) {
  std::vector<std::size_t> starts(std::size_t{num_ids} + 1, 0);
  for (const auto& frame : frames)
    for (const WorkBox& b : frame) ++starts[std::size_t{b.id} + 1];
  for (std::size_t k = 1; k < starts.size(); ++k) starts[k] += starts[k - 1];
  return starts;
}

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

// Size and rotation of a box, carried beside the WorkBox only for the events file.
struct Shape {
  Vec3 size;
  Quat rotation;
};
using ShapeFrames = std::vector<std::vector<Shape>>;

// The devkit's interpolate_tracks on one scene: frames[t] gets, appended at its end, a box for every
// id whose span covers t without a box at t. The right weight is (t_R - t) / (t_R - t_L), as written
// in the devkit (mirrored for holes longer than one frame). `shapes` (optional, parallel to `frames`)
// gets the interpolated sizes (the same weights) and rotations (slerp at the same weight).
void interpolate(std::vector<std::vector<WorkBox>>& frames, const std::vector<std::int64_t>& ts,
                 std::uint32_t num_ids, ShapeFrames* shapes) {
  struct Entry {
    std::uint32_t frame;
    std::uint32_t pos;  // index in its frame (32-bit: the entry stays as small as without it)
    WorkBox box;
  };
  const std::vector<std::size_t> starts = group_starts(frames, num_ids);
  std::vector<Entry> entries(starts.back());
  std::vector<std::size_t> next(starts.begin(), starts.end() - 1);
  std::vector<std::uint32_t> first_seen;  // the ids in order of first appearance
  for (std::size_t f = 0; f < frames.size(); ++f) {
    for (std::size_t i = 0; i < frames[f].size(); ++i) {
      const WorkBox& b = frames[f][i];
      if (next[b.id] == starts[b.id]) first_seen.push_back(b.id);
      entries[next[b.id]++] = {static_cast<std::uint32_t>(f), static_cast<std::uint32_t>(i), b};
    }
  }
  // Loop order of the devkit: timestamps outer, ids inner; collecting per frame keeps that order.
  std::vector<std::vector<WorkBox>> added(frames.size());
  ShapeFrames added_shapes(shapes ? frames.size() : 0);
  for (const std::uint32_t id : first_seen) {
    const std::span<const Entry> group(entries.data() + starts[id], starts[id + 1] - starts[id]);
    const std::size_t first = group.front().frame, last = group.back().frame;
    std::size_t k = 0;  // first entry with frame > t
    for (std::size_t t = first; t <= last; ++t) {
      while (k < group.size() && group[k].frame <= t) ++k;
      if (group[k - 1].frame == t) continue;
      const Entry& right = group[k];
      const Entry& left = group[k - 1];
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
      if (shapes) {
        const Shape& ls = (*shapes)[left.frame][left.pos];
        const Shape& rs = (*shapes)[right.frame][right.pos];
        Shape ns;
        for (int c = 0; c < 3; ++c) ns.size[c] = (1.0 - r) * ls.size[c] + r * rs.size[c];
        ns.rotation = quaternion_slerp(ls.rotation, rs.rotation, r);
        added_shapes[t].push_back(ns);
      }
    }
  }
  for (std::size_t f = 0; f < frames.size(); ++f) {
    frames[f].insert(frames[f].end(), added[f].begin(), added[f].end());
    if (shapes) (*shapes)[f].insert((*shapes)[f].end(), added_shapes[f].begin(), added_shapes[f].end());
  }
}

std::vector<std::vector<BoxFootprint>> to_footprints(const ShapeFrames& frames) {
  std::vector<std::vector<BoxFootprint>> out(frames.size());
  for (std::size_t f = 0; f < frames.size(); ++f) {
    out[f].reserve(frames[f].size());
    for (const auto& s : frames[f]) out[f].push_back({s.size[0], s.size[1], quaternion_yaw(s.rotation)});
  }
  return out;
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

double dot4(const Quat& a, const Quat& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

// pyquaternion's _fast_normalise: unchanged when unit within 1e-14 (is_unit) or zero; Pade
// approximation of the norm when close to one.
Quat fast_normalise(Quat q) {
  const double mag2 = dot4(q, q);
  if (std::fabs(1.0 - mag2) < 1e-14 || mag2 == 0.0) return q;
  const double mag = std::fabs(1.0 - mag2) < 2.107342e-08 ? (1.0 + mag2) / 2.0 : std::sqrt(mag2);
  for (double& c : q) c /= mag;
  return q;
}

}  // namespace

Quat quaternion_slerp(const Quat& q0_in, const Quat& q1_in, double amount) {
  Quat q0 = fast_normalise(q0_in);
  const Quat q1 = fast_normalise(q1_in);
  amount = std::clamp(amount, 0.0, 1.0);
  double d = dot4(q0, q1);
  if (d < 0.0) {  // the shorter way round
    for (double& c : q0) c = -c;
    d = -d;
  }
  Quat qr;
  if (d > 0.9995) {
    for (int c = 0; c < 4; ++c) qr[c] = q0[c] + amount * (q1[c] - q0[c]);
    return fast_normalise(qr);
  }
  const double theta_0 = std::acos(d);
  const double sin_theta_0 = std::sin(theta_0);
  const double theta = theta_0 * amount;
  const double sin_theta = std::sin(theta);
  const double s0 = std::cos(theta) - d * sin_theta / sin_theta_0;
  const double s1 = sin_theta / sin_theta_0;
  for (int c = 0; c < 4; ++c) qr[c] = s0 * q0[c] + s1 * q1[c];
  return fast_normalise(qr);
}

double quaternion_yaw(const Quat& q) {
  const Rotation r = rotation_matrix(q);  // the map direction of the box's x axis: r * (1, 0, 0)
  return std::atan2(r[1][0], r[0][0]);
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
                            FilterCounts& gc, FilterCounts& pc, bool event_details) {
  static const std::vector<TrackBox> kNoBoxes;
  SceneTracks st;
  st.token = scene.token;
  st.name = scene.name;
  const std::size_t nf = scene.samples.size();
  st.timestamps.resize(nf);
  std::vector<std::vector<WorkBox>> gframes(nf), pframes(nf);
  ShapeFrames gshapes(event_details ? nf : 0), pshapes(event_details ? nf : 0);
  Interner gt_ids, pred_ids;
  for (std::size_t f = 0; f < nf; ++f) {
    const GtSample& s = scene.samples[f];
    st.timestamps[f] = s.timestamp;
    if (f > 0 && !(s.timestamp > st.timestamps[f - 1])) {
      throw InputError("sample.json", sample_place(s.token),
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
      if (event_details) gshapes[f].push_back({b.size, b.rotation});
    }
    const auto it = results.samples.find(s.token);
    const auto& preds = it == results.samples.end() ? kNoBoxes : it->second;
    const std::vector<BoxShape>* shapes = nullptr;
    if (event_details && !preds.empty()) {
      const auto sh = results.shapes.find(s.token);
      if (sh == results.shapes.end() || sh->second.size() != preds.size())
        throw Error("scene pictures and events need the results read with their shapes");
      shapes = &sh->second;
    }
    pframes[f].reserve(preds.size());
    for (std::size_t i = 0; i < preds.size(); ++i) {
      const TrackBox& b = preds[i];
      ++pc.total;
      if (!in_range(b.translation, s.ego_translation, b.name, cfg)) continue;
      ++pc.after_range;
      if (b.num_pts == 0) continue;
      ++pc.after_points;
      if (in_any_rack(b.translation, b.name, s.racks)) continue;
      ++pc.after_racks;
      pframes[f].push_back({b.translation[0], b.translation[1], b.score, pred_ids.id(b.tracking_id), b.name});
      if (shapes) pshapes[f].push_back({(*shapes)[i].size, (*shapes)[i].rotation});
    }
  }
  // Track scores: numpy mean of each id's surviving boxes in the scene (regardless of class).
  {
    const std::vector<std::size_t> starts = group_starts(pframes, pred_ids.size());
    std::vector<double> scores(starts.back());
    std::vector<std::size_t> next(starts.begin(), starts.end() - 1);
    for (const auto& fr : pframes)
      for (const auto& b : fr) scores[next[b.id]++] = b.score;
    std::vector<double> mean(pred_ids.size());
    for (std::size_t k = 0; k < mean.size(); ++k)
      mean[k] = numpy::mean(std::span<const double>(scores.data() + starts[k], starts[k + 1] - starts[k]));
    for (auto& fr : pframes)
      for (auto& b : fr) b.score = mean[b.id];
  }
  interpolate(gframes, st.timestamps, gt_ids.size(), event_details ? &gshapes : nullptr);
  interpolate(pframes, st.timestamps, pred_ids.size(), event_details ? &pshapes : nullptr);
  for (const auto& fr : gframes) gc.after_interpolation += fr.size();
  for (const auto& fr : pframes) pc.after_interpolation += fr.size();
  st.gt = to_points(gframes);
  st.pred = to_points(pframes);
  st.num_gt_ids = gt_ids.size();
  st.num_pred_ids = pred_ids.size();
  if (event_details) {
    st.gt_id_names = gt_ids.names();
    st.pred_id_names = pred_ids.names();
    st.gt_footprints = to_footprints(gshapes);
    st.pred_footprints = to_footprints(pshapes);
  }
  return st;
}

}  // namespace

std::vector<SceneTracks> build_scene_tracks(const GroundTruth& gt, const TrackingResults& results,
                                            const EvalConfig& cfg, FilterCounts* gt_counts,
                                            FilterCounts* pred_counts, unsigned threads, bool event_details) {
  const std::size_t n = gt.scenes.size();
  std::vector<SceneTracks> out(n);
  std::vector<FilterCounts> gcs(n), pcs(n);
  parallel_for(n, threads, [&](std::size_t i) {
    out[i] = build_one_scene(gt.scenes[i], results, cfg, gcs[i], pcs[i], event_details);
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
