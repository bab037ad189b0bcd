#pragma once
// The centre-point tracker of CenterPoint with the tracklet lifecycle of CBMOT: detections are moved back
// by velocity x lag and associated to tracklets by centre distance within per-class gates; matched
// tracklets take the new box, coasting ones move forward at constant velocity. Which tracklets live and
// which are written is decided by the count or score lifecycle (TrackerConfig).
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "scoretrack/core/box.hpp"
#include "scoretrack/tracking/association.hpp"
#include "scoretrack/tracking/tracker.hpp"
#include "scoretrack/tracking/tracker_config.hpp"

namespace scoretrack::tracking {

// The constant-velocity motion step of the point tracker, with the float rounding of each reference.

// Offset that moves a detection back to the previous frame's time: -velocity x lag (float64).
inline Vec2 back_offset(const Vec2& velocity, double lag) {
  return {velocity[0] * -1.0 * lag, velocity[1] * -1.0 * lag};
}

// The detection centre moved back, as compared with tracklet centres (float32).
inline Point2f back_projected_centre(const Vec2& ct, const Vec2& back, Backprojection flavour) {
  if (flavour == Backprojection::centerpoint) {
    // float64 centre + float32-rounded offset, rounded once to float32.
    return {static_cast<float>(ct[0] + static_cast<double>(static_cast<float>(back[0]))),
            static_cast<float>(ct[1] + static_cast<double>(static_cast<float>(back[1])))};
  }
  return {static_cast<float>(ct[0]) + static_cast<float>(back[0]),
          static_cast<float>(ct[1]) + static_cast<float>(back[1])};
}

// A coasting tracklet's centre one frame later: moved forward by its last offset (float64).
inline Vec2 coast(const Vec2& ct, const Vec2& back) {
  return {ct[0] - back[0], ct[1] - back[1]};
}

struct Tracklet {
  Box box;      // the last matched detection; box.score is the tracklet's (refined) score
  Vec2 ct{};    // centre used for association; moves while coasting, unlike box.translation
  Vec2 back{};  // -velocity x lag of the frame it was last matched in
  std::uint64_t id = 0;
  int age = 1;     // 1 when matched this frame, +1 per missed frame
  int active = 0;  // consecutive frames in which it was matched (or activated while coasting)
};

class PointTracker final : public Tracker {
 public:
  explicit PointTracker(TrackerConfig config);

  // Start of a scene: all tracklets are forgotten. Ids keep counting so they are unique in a file.
  void reset() override { tracks_.clear(); }
  std::uint64_t ids_issued() const override { return next_id_; }

  // Processes one frame (lag in seconds since the previous frame of the scene) and returns the boxes
  // to write, in the reference order: matched, newborn, then activated coasting tracklets. The result
  // is valid until the next call.
  const std::vector<TrackOutput>& step(std::span<const Box> detections, double lag) override;

  std::span<const MatchRecord> last_matches() const override { return records_; }

  const std::vector<Tracklet>& tracklets() const { return tracks_; }
  const TrackerConfig& config() const { return config_; }

 private:
  Tracklet birth(const Box& det, double lag) const;
  void associate_all();
  void emit();

  TrackerConfig config_;
  std::unique_ptr<Associator> associator_;
  std::uint64_t next_id_ = 0;
  std::vector<Tracklet> tracks_;
  // Per-frame scratch, kept to reuse its memory.
  std::vector<Tracklet> candidates_;
  std::vector<Tracklet> next_;
  std::vector<Match> matches_;
  std::vector<MatchRecord> records_;
  std::vector<TrackOutput> out_;
  std::vector<int> class_dets_, class_tracks_;
  std::vector<Point2f> det_points_, track_points_;
  std::vector<unsigned char> det_matched_, track_matched_;
};

}  // namespace scoretrack::tracking
