#include "scoretrack/tracking/point_tracker.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <ostream>
#include <string>

namespace scoretrack::tracking {
namespace {

Box box(ObjectClass c, double x, double y, double vx, double vy, double score) {
  Box b;
  b.name = c;
  b.translation = {x, y, 1.0};
  b.size = {2, 4, 1.5};
  b.velocity = {vx, vy};
  b.score = score;
  return b;
}

std::vector<std::uint64_t> ids(const std::vector<TrackOutput>& out) {
  std::vector<std::uint64_t> v;
  for (const auto& o : out) v.push_back(o.id);
  return v;
}

const Tracklet* find_track(const PointTracker& t, std::uint64_t id) {
  for (const auto& tr : t.tracklets()) {
    if (tr.id == id) return &tr;
  }
  return nullptr;
}

// tracker.md section 2.6, checked there against CenterPoint's pub_tracker.py.
TEST(PointTracker, ReproducesCenterPointWorkedExample) {
  PointTracker t(*preset("centerpoint"));
  using enum ObjectClass;
  EXPECT_EQ(ids(t.step(std::vector{box(car, 10, 0, 10, 0, .9), box(pedestrian, 0, 5, 0, 1, .6)}, 0.0)),
            (std::vector<std::uint64_t>{1, 2}));
  EXPECT_EQ(ids(t.step(std::vector{box(car, 15.2, 0.1, 10, 0, .8), box(pedestrian, 0.3, 5.6, 0, 1, .5),
                                   box(pedestrian, 30, 30, 0, 0, .3)},
                       0.5)),
            (std::vector<std::uint64_t>{1, 2, 3}));
  EXPECT_EQ(ids(t.step(std::vector{box(pedestrian, 0.1, 6.0, 0, 1, .55)}, 0.5)),
            (std::vector<std::uint64_t>{2}));
  const Tracklet* car_track = find_track(t, 1);
  ASSERT_NE(car_track, nullptr);
  EXPECT_DOUBLE_EQ(car_track->ct[0], 20.2);  // coasted forward by its velocity
  EXPECT_EQ(car_track->age, 2);
  EXPECT_EQ(ids(t.step(std::vector{box(car, 25.3, 0.0, 10, 0, .85)}, 0.5)), (std::vector<std::uint64_t>{1}));
  EXPECT_EQ(find_track(t, 3)->age, 3);
  // Track 3 has missed frames 2 and 3; one more miss and max_age 3 ends it.
  t.step(std::vector{box(car, 30.3, 0.0, 10, 0, .85)}, 0.5);
  EXPECT_EQ(find_track(t, 3), nullptr);
}

struct Row {
  std::optional<ScoreUpdate> update;          // nullopt: count lifecycle with max_age 3
  std::vector<std::optional<double>> scores;  // per frame; nullopt = deleted
  std::vector<bool> written;
};

// Failure output and test listings show the row, not its bytes.
void PrintTo(const Row& r, std::ostream* os) {
  *os << (r.update ? score_update_name(*r.update) : "count") << " scores";
  for (const auto& s : r.scores) *os << ' ' << (s ? std::to_string(*s) : "-");
}

// tracker.md section 3.7, checked there against CBMOT's tracker.py: one car detected with scores
// 0.6, 0.5, -, 0.3, - ... and a far-away barrier that keeps every frame non-empty.
class CbmotWorkedExample : public ::testing::TestWithParam<Row> {};

TEST_P(CbmotWorkedExample, ScoresAndWrittenFramesMatchTheReference) {
  const Row& row = GetParam();
  TrackerConfig c = *preset(row.update ? "cbmot-score" : "cbmot-count");
  if (row.update) c.score_update = *row.update;
  PointTracker t(c);
  const std::optional<double> car_scores[] = {0.6,          0.5,          std::nullopt, 0.3,
                                              std::nullopt, std::nullopt, std::nullopt, std::nullopt};
  for (std::size_t f = 0; f < 8; ++f) {
    std::vector<Box> dets{box(ObjectClass::barrier, 100, 100, 0, 0, 0.5)};
    if (car_scores[f]) dets.push_back(box(ObjectClass::car, 0, 0, 0, 0, *car_scores[f]));
    const auto& out = t.step(dets, f == 0 ? 0.0 : 0.5);
    bool car_written = false;
    for (const auto& o : out) {
      EXPECT_NE(o.box.name, ObjectClass::barrier) << "barrier is tracked but not a tracking class";
      if (o.box.name == ObjectClass::car) {
        car_written = true;
        EXPECT_EQ(o.id, 2u) << "the car tracklet keeps its id";  // the barrier was born first
      }
    }
    const Tracklet* car = nullptr;
    for (const auto& tr : t.tracklets()) {
      if (tr.box.name == ObjectClass::car) car = &tr;
    }
    if (!row.scores[f]) {
      EXPECT_EQ(car, nullptr) << "frame " << f;
      continue;
    }
    ASSERT_NE(car, nullptr) << "frame " << f;
    EXPECT_NEAR(car->box.score, *row.scores[f], 1e-6) << "frame " << f;
    EXPECT_EQ(car_written, row.written[f]) << "frame " << f;
  }
}

constexpr auto kNone = std::nullopt;
INSTANTIATE_TEST_SUITE_P(Tracker, CbmotWorkedExample,
                         ::testing::Values(Row{ScoreUpdate::multiplication,
                                               {0.6, 0.7, 0.5, 0.51, 0.31, 0.11, kNone, kNone},
                                               {true, true, false, true, false, false, false, false}},
                                           Row{ScoreUpdate::parallel_addition,
                                               {0.6, 0.727273, 0.527273, 0.656954, 0.456954, 0.256954,
                                                0.056954, kNone},
                                               {true, true, false, true, false, false, false, false}},
                                           Row{ScoreUpdate::addition,
                                               {0.6, 0.9, 0.7, 0.8, 0.6, 0.4, 0.2, kNone},
                                               {true, true, false, true, false, false, false, false}},
                                           Row{ScoreUpdate::max,
                                               {0.6, 0.5, 0.3, 0.3, 0.1, kNone, kNone, kNone},
                                               {true, true, false, true, false, false, false, false}},
                                           Row{std::nullopt,
                                               {0.6, 0.5, 0.5, 0.3, 0.3, 0.3, kNone, kNone},
                                               {true, true, false, true, false, false, false, false}}),
                         [](const ::testing::TestParamInfo<Row>& info) {
                           return info.param.update ? std::string(score_update_name(*info.param.update))
                                                    : std::string("count");
                         });

// Number of consecutive misses a lone tracklet with `score` survives under decay 0.2.
int misses_survived(double score) {
  PointTracker t(*preset("cbmot-score"));
  t.step(std::vector{box(ObjectClass::car, 0, 0, 0, 0, score), box(ObjectClass::barrier, 90, 90, 0, 0, 1.0)},
         0);
  int misses = 0;
  for (;;) {
    t.step(std::vector{box(ObjectClass::barrier, 90, 90, 0, 0, 1.0)}, 0.5);
    bool alive = false;
    for (const auto& tr : t.tracklets()) alive |= tr.box.name == ObjectClass::car;
    if (!alive) return misses;
    ++misses;
  }
}

TEST(ScoreLifecycle, DecaySubtractsOncePerFrameInFloat64LikeTheReference) {
  EXPECT_EQ(misses_survived(0.9), 4);
  EXPECT_EQ(misses_survived(0.5), 2);
  EXPECT_EQ(misses_survived(0.8), 4);  // 0.8-0.2-0.2-0.2-0.2 = 5.6e-17 > 0
  EXPECT_EQ(misses_survived(0.6), 2);  // 0.6-0.2-0.2-0.2 = -5.6e-17
}

TEST(ScoreLifecycle, MatchDecaysTrackletScoreBeforeFusingAndClipsAtZero) {
  TrackerConfig c = *preset("cbmot-score");
  c.decay = 0.3;
  c.deletion_threshold = -1.0;  // keep the tracklet alive while its score goes negative
  PointTracker t(c);
  t.step(std::vector{box(ObjectClass::car, 0, 0, 0, 0, 0.2)}, 0);
  t.step(std::vector{box(ObjectClass::barrier, 90, 90, 0, 0, 1.0)},
         0.5);  // miss: 0.2 - 0.3 = -0.1 (unclipped)
  EXPECT_NEAR(find_track(t, 1)->box.score, -0.1, 1e-12);
  const auto& out = t.step(std::vector{box(ObjectClass::car, 0, 0, 0, 0, 0.4)}, 0.5);
  ASSERT_EQ(out.size(), 1u);
  // b = clip(-0.1 - 0.3, 0, 1) = 0, so 1 - (1 - 0.4)(1 - 0) = 0.4.
  EXPECT_NEAR(out[0].box.score, 0.4, 1e-12);
  EXPECT_EQ(out[0].id, 1u);
}

TEST(ScoreLifecycle, ActivationThresholdWritesCoastingTrackletsWithTheirLastBox) {
  TrackerConfig c = *preset("cbmot-score");
  c.activation_threshold = 0.5;
  PointTracker t(c);
  t.step(std::vector{box(ObjectClass::car, 1, 2, 4, 0, 0.9)}, 0);
  const auto& out = t.step(std::vector{box(ObjectClass::barrier, 90, 90, 0, 0, 1.0)}, 0.5);
  ASSERT_EQ(out.size(), 1u);  // 0.9 - 0.2 = 0.7 > 0.5: written while coasting
  EXPECT_NEAR(out[0].box.score, 0.7, 1e-12);
  EXPECT_DOUBLE_EQ(out[0].box.translation[0], 1.0);  // the box written is not moved
  EXPECT_DOUBLE_EQ(find_track(t, 1)->ct[0], 1.0);    // lag 0 in its birth frame: no motion offset
  const auto& out2 = t.step(std::vector{box(ObjectClass::barrier, 90, 90, 0, 0, 1.0)}, 0.5);
  EXPECT_TRUE(out2.empty());  // 0.5 is not > 0.5
}

TEST(ScoreLifecycle, DetectionThresholdOnlyGovernsNewbornsAfterTheFirstFrame) {
  TrackerConfig c = *preset("cbmot-score");
  c.detection_threshold = 0.5;
  PointTracker t(c);
  // Tracklets born while there are no tracklets are active regardless of the detection threshold.
  EXPECT_EQ(t.step(std::vector{box(ObjectClass::car, 0, 0, 0, 0, 0.3)}, 0).size(), 1u);
  // Later newborns need score > detection threshold to be written.
  const auto& out =
      t.step(std::vector{box(ObjectClass::car, 0, 0, 0, 0, 0.3), box(ObjectClass::car, 50, 0, 0, 0, 0.3),
                         box(ObjectClass::car, 80, 0, 0, 0, 0.6)},
             0.5);
  EXPECT_EQ(ids(out), (std::vector<std::uint64_t>{1, 3}));
}

TEST(ScoreLifecycle, MinHitsDelaysWritingExceptForFirstFrameTracklets) {
  TrackerConfig c = *preset("cbmot-count");
  c.min_hits = 2;
  PointTracker t(c);
  EXPECT_EQ(ids(t.step(std::vector{box(ObjectClass::car, 0, 0, 0, 0, 0.5)}, 0)),
            (std::vector<std::uint64_t>{1}));
  EXPECT_EQ(
      ids(t.step(std::vector{box(ObjectClass::car, 0, 0, 0, 0, 0.5), box(ObjectClass::car, 40, 0, 0, 0, 0.5)},
                 0.5)),
      (std::vector<std::uint64_t>{1}));
  EXPECT_EQ(
      ids(t.step(std::vector{box(ObjectClass::car, 0, 0, 0, 0, 0.5), box(ObjectClass::car, 40, 0, 0, 0, 0.5)},
                 0.5)),
      (std::vector<std::uint64_t>{1, 2}));
}

TEST(PointTracker, EmptyFrameEndsEveryTracklet) {
  PointTracker t(*preset("centerpoint"));
  t.step(std::vector{box(ObjectClass::car, 0, 0, 0, 0, 0.5)}, 0);
  t.step(std::vector<Box>{}, 0.5);
  EXPECT_TRUE(t.tracklets().empty());
  EXPECT_EQ(ids(t.step(std::vector{box(ObjectClass::car, 0, 0, 0, 0, 0.5)}, 0.5)),
            (std::vector<std::uint64_t>{2}));
}

TEST(PointTracker, FrameWithOnlyUntrackedClassesLetsTrackletsCoast) {
  PointTracker t(*preset("centerpoint"));
  t.step(std::vector{box(ObjectClass::car, 0, 0, 0, 0, 0.5)}, 0);
  EXPECT_TRUE(t.step(std::vector{box(ObjectClass::barrier, 5, 5, 0, 0, 0.5)}, 0.5).empty());
  EXPECT_EQ(t.tracklets().size(), 1u);
  EXPECT_EQ(ids(t.step(std::vector{box(ObjectClass::car, 0, 0, 0, 0, 0.5)}, 0.5)),
            (std::vector<std::uint64_t>{1}));
}

TEST(PointTracker, DetectionsOnlyMatchTrackletsOfTheirClass) {
  PointTracker t(*preset("centerpoint"));
  t.step(std::vector{box(ObjectClass::car, 0, 0, 0, 0, 0.5)}, 0);
  EXPECT_EQ(ids(t.step(std::vector{box(ObjectClass::truck, 0, 0, 0, 0, 0.5)}, 0.5)),
            (std::vector<std::uint64_t>{2}));
}

TEST(PointTracker, VelocityCompensationMovesTheDetectionBackByVelocityTimesLag) {
  PointTracker t(*preset("centerpoint"));  // car gate 4 m
  t.step(std::vector{box(ObjectClass::car, 0, 0, 0, 0, 0.5)}, 0);
  // 10 m away, but moving at 20 m/s for 0.5 s: back-projected onto the tracklet.
  EXPECT_EQ(ids(t.step(std::vector{box(ObjectClass::car, 10, 0, 20, 0, 0.5)}, 0.5)),
            (std::vector<std::uint64_t>{1}));
  // Without the velocity it would be a new track.
  PointTracker u(*preset("centerpoint"));
  u.step(std::vector{box(ObjectClass::car, 0, 0, 0, 0, 0.5)}, 0);
  EXPECT_EQ(ids(u.step(std::vector{box(ObjectClass::car, 10, 0, 0, 0, 0.5)}, 0.5)),
            (std::vector<std::uint64_t>{2}));
}

TEST(PointTracker, GateIsInclusive) {
  TrackerConfig c = *preset("centerpoint");
  c.max_distance[class_index(ObjectClass::car)] = 2.0;
  PointTracker t(c);
  t.step(std::vector{box(ObjectClass::car, 0, 0, 0, 0, 0.5)}, 0);
  EXPECT_EQ(ids(t.step(std::vector{box(ObjectClass::car, 2.0, 0, 0, 0, 0.5)}, 0.5)),
            (std::vector<std::uint64_t>{1}));
  EXPECT_EQ(ids(t.step(std::vector{box(ObjectClass::car, 4.001, 0, 0, 0, 0.5)}, 0.5)),
            (std::vector<std::uint64_t>{2}));
}

}  // namespace
}  // namespace scoretrack::tracking
