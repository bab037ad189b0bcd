#pragma once
// What the fusion stage sees of one frame: the first source's tracklets (the score tracker's whole
// tracklet list, or the boxes of a tracking submission), the second source's (camera) tracklets, and the
// scene's median detection speeds.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "scoretrack/core/attributes.hpp"
#include "scoretrack/core/box.hpp"

namespace scoretrack::fusion {

// A tracklet of the first source. CBMOT passes the tracker's whole list (matched, newborn and coasting,
// written or not) to the fusion and filters by `active >= min_hits` only afterwards (main.py 227-239).
struct FirstTracklet {
  Box box;    // the last matched detection: class (detection_name), attribute, velocity; score = refined
  Vec2 ct{};  // the association centre (the tracker's `ct`, moved while coasting)
  std::int64_t id = 0;   // the source's id, unique within the scene
  bool writable = true;  // active >= min_hits and an output class of its tracker
};

// A tracklet of the second source.
struct SecondTracklet {
  Box box;                    // box.name = tracking_name (used for matching); box.score = tracking_score
  ObjectClass written_class;  // detection_name: what CBMOT writes as the output's tracking_name
  std::int64_t id = 0;        // after relinking
  bool writable = true;       // written_class is an output class
};

// A fused output box; `id` is the common id within the scene (CBMOT's id log, -1 possible).
struct FusedBox {
  Box box;
  std::int64_t id = 0;
  bool writable = true;
};

// np.median of |velocity| of the scene's detections, per class and attribute (fusion.py 137-171).
class SpeedMedians {
 public:
  void clear();
  void add(ObjectClass cls, BoxAttribute attribute, double speed);
  void finish();  // computes the medians; add() may not be called afterwards until clear()
  // nullopt when the scene had no detection of that class and attribute.
  std::optional<double> median(ObjectClass cls, BoxAttribute attribute) const;

 private:
  static std::size_t key(ObjectClass c, BoxAttribute a) {
    return class_index(c) * kNumBoxAttributes + static_cast<std::size_t>(a);
  }
  std::array<std::vector<double>, kNumDetectionClasses * kNumBoxAttributes> speeds_;
  std::array<std::optional<double>, kNumDetectionClasses * kNumBoxAttributes> medians_;
};

// eucl1D of fusion.py: sqrt(vx**2 + vy**2) in float64.
double speed_of(const Vec2& velocity);

struct FusionFrame {
  std::span<const FirstTracklet> first;
  std::span<const SecondTracklet> second;
  const SpeedMedians* medians = nullptr;
};

}  // namespace scoretrack::fusion
