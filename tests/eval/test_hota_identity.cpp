// TrackEval's HOTA and Identity metrics on hand-computed sequences, including its corner cases (no GT,
// no predictions, a track that switches twice), and their use on the devkit's boxes.
#include <gtest/gtest.h>

#include <cmath>

#include "eval_test_support.hpp"
#include "scoretrack/eval/extra_metrics.hpp"
#include "scoretrack/eval/extra_metrics_output.hpp"
#include "scoretrack/eval/hota.hpp"
#include "scoretrack/eval/identity.hpp"

namespace scoretrack::eval {
namespace {

using testing::make_scene;
using testing::Pt;

// A sequence from per-frame (gt ids, tracker ids, similarity rows).
struct F {
  std::vector<std::uint32_t> g, t;
  std::vector<double> sim;
};
Sequence seq(std::uint32_t ng, std::uint32_t nt, const std::vector<F>& frames) {
  Sequence s;
  s.num_gt_ids = ng;
  s.num_tracker_ids = nt;
  for (const auto& f : frames) s.frames.push_back({f.g, f.t, f.sim});
  return s;
}

// One GT object over `n` frames, every frame matched by tracker `ids[k]` with similarity `sim`.
Sequence single_object(const std::vector<std::uint32_t>& ids, double sim) {
  std::uint32_t nt = 0;
  std::vector<F> frames;
  for (const auto id : ids) {
    frames.push_back({{0}, {id}, {sim}});
    nt = std::max(nt, id + 1);
  }
  return seq(1, nt, frames);
}

TEST(HotaAlphas, AreNumpysArange) {
  const HotaArray& a = hota_alphas();
  EXPECT_EQ(a.front(), 0.05);
  EXPECT_EQ(a[1], 0.1);
  EXPECT_EQ(a[2], 0.05 + 2 * 0.05);  // 0.15000000000000002, not 0.15
  EXPECT_NEAR(a.back(), 0.95, 1e-15);
}

TEST(Hota, PerfectTrackScoresOne) {
  const HotaResult r = hota_sequence(single_object({0, 0, 0}, 1.0));
  for (std::size_t a = 0; a < kNumHotaAlphas; ++a) {
    EXPECT_EQ(r.tp[a], 3);
    EXPECT_EQ(r.fn[a], 0);
    EXPECT_EQ(r.fp[a], 0);
    EXPECT_DOUBLE_EQ(r.hota[a], 1.0);
    EXPECT_DOUBLE_EQ(r.loc_a[a], 1.0);
  }
  const IdentityResult id = identity_sequence(single_object({0, 0, 0}, 1.0));
  EXPECT_EQ(id.idtp, 3);
  EXPECT_DOUBLE_EQ(id.idf1, 1.0);
}

TEST(Hota, SimilarityDecidesAtWhichAlphasAPairCounts) {
  // Similarity 0.62 (a centre 0.76 m off): matched at alpha 0.05 ... 0.60 (12 thresholds), not above.
  const HotaResult r = hota_sequence(single_object({0, 0, 0}, 0.62));
  for (std::size_t a = 0; a < kNumHotaAlphas; ++a) {
    const bool matched = a < 12;
    EXPECT_EQ(r.tp[a], matched ? 3 : 0) << a;
    EXPECT_EQ(r.fn[a], matched ? 0 : 3) << a;
    EXPECT_EQ(r.fp[a], matched ? 0 : 3) << a;
    EXPECT_DOUBLE_EQ(r.hota[a], matched ? 1.0 : 0.0) << a;
    EXPECT_DOUBLE_EQ(r.loc_a[a], matched ? 0.62 : 1.0) << a;  // no match: max(1e-10, 0) / max(1e-10, 0)
  }
  EXPECT_NEAR(alpha_mean(r.hota), 12.0 / 19, 1e-15);
  EXPECT_NEAR(alpha_mean(r.loc_a), (12 * 0.62 + 7) / 19, 1e-15);
  EXPECT_NEAR(alpha_mean(r.det_re), 12.0 / 19, 1e-15);
}

TEST(Hota, ATrackThatSwitchesTwice) {
  // GT 0 in six frames, tracked by 0, 0, 1, 1, 0, 0: t0 covers 4 frames, t1 2.
  const Sequence s = single_object({0, 0, 1, 1, 0, 0}, 1.0);
  const HotaResult r = hota_sequence(s);
  for (std::size_t a = 0; a < kNumHotaAlphas; ++a) {
    EXPECT_EQ(r.tp[a], 6);
    EXPECT_DOUBLE_EQ(r.det_a[a], 1.0);
    // AssA = (4 * 4/(6+4-4) + 2 * 2/(6+2-2)) / 6 = 5/9; AssRe the same; AssPr = (4*4/4 + 2*2/2)/6 = 1.
    EXPECT_NEAR(r.ass_a[a], 5.0 / 9, 1e-15);
    EXPECT_NEAR(r.ass_re[a], 5.0 / 9, 1e-15);
    EXPECT_NEAR(r.ass_pr[a], 1.0, 1e-15);
    EXPECT_NEAR(r.hota[a], std::sqrt(5.0 / 9), 1e-15);
  }
  // IDF1: GT 0 is paired with t0 (4 frames): IDTP 4, IDFN 2, IDFP 2 (t1's frames).
  const IdentityResult id = identity_sequence(s);
  EXPECT_EQ(id.idtp, 4);
  EXPECT_EQ(id.idfn, 2);
  EXPECT_EQ(id.idfp, 2);
  EXPECT_NEAR(id.idr, 4.0 / 6, 1e-15);
  EXPECT_NEAR(id.idp, 4.0 / 6, 1e-15);
  EXPECT_NEAR(id.idf1, 2.0 / 3, 1e-15);
}

TEST(Hota, NoGroundTruthCountsEveryPredictionAsFalsePositive) {
  const Sequence s = seq(0, 2, {{{}, {0, 1}, {}}, {{}, {0}, {}}, {{}, {1, 0}, {}}});
  const HotaResult r = hota_sequence(s);
  for (std::size_t a = 0; a < kNumHotaAlphas; ++a) {
    EXPECT_EQ(r.fp[a], 5);
    EXPECT_EQ(r.tp[a], 0);
    EXPECT_EQ(r.fn[a], 0);
    EXPECT_EQ(r.hota[a], 0);
    EXPECT_EQ(r.loc_a[a], 1);  // TrackEval's early return sets LocA to 1
  }
  const IdentityResult id = identity_sequence(s);
  EXPECT_EQ(id.idfp, 5);
  EXPECT_EQ(id.idtp, 0);
  EXPECT_EQ(id.idf1, 0);
}

TEST(Hota, NoPredictionsCountsEveryGtBoxAsMiss) {
  const Sequence s = seq(2, 0, {{{0, 1}, {}, {}}, {{0, 1}, {}, {}}});
  const HotaResult r = hota_sequence(s);
  for (std::size_t a = 0; a < kNumHotaAlphas; ++a) {
    EXPECT_EQ(r.fn[a], 4);
    EXPECT_EQ(r.tp[a], 0);
    EXPECT_EQ(r.hota[a], 0);
    EXPECT_EQ(r.loc_a[a], 1);
  }
  const IdentityResult id = identity_sequence(s);
  EXPECT_EQ(id.idfn, 4);
  EXPECT_EQ(id.idf1, 0);
  // Both empty: nothing counted, LocA 1.
  const HotaResult e = hota_sequence(seq(0, 0, {{{}, {}, {}}}));
  EXPECT_EQ(e.tp[0] + e.fn[0] + e.fp[0], 0);
  EXPECT_EQ(e.loc_a[0], 1);
}

TEST(Hota, GlobalAlignmentBeatsTheLocallyBetterSwap) {
  // GT a, b and trackers x, y paired for four frames; in frame 4 the crossed pairs are closer
  // (0.9 against 0.5). HOTA's score alignment x similarity keeps a-x, b-y; a per-frame similarity
  // assignment would swap them.
  std::vector<F> frames(4, F{{0, 1}, {0, 1}, {1.0, 0.0, 0.0, 1.0}});
  frames.push_back({{0, 1}, {0, 1}, {0.5, 0.9, 0.9, 0.5}});
  const Sequence s = seq(2, 2, frames);
  const HotaResult r = hota_sequence(s);
  // alpha <= 0.5: ten matches, each GT with its own tracker throughout: AssA 1.
  EXPECT_EQ(r.tp[9], 10);
  EXPECT_DOUBLE_EQ(r.ass_a[0], 1.0);
  EXPECT_DOUBLE_EQ(r.ass_a[9], 1.0);
  EXPECT_DOUBLE_EQ(r.loc_a[0], (8 + 0.5 + 0.5) / 10);
  // alpha > 0.5: frame 4 unmatched: TP 8, FN 2, FP 2, AssA = 2 * 4 * 4/(5+5-4) / 8 = 2/3.
  EXPECT_EQ(r.tp[10], 8);
  EXPECT_EQ(r.fn[10], 2);
  EXPECT_EQ(r.fp[10], 2);
  EXPECT_NEAR(r.det_a[10], 8.0 / 12, 1e-15);
  EXPECT_NEAR(r.ass_a[10], 2.0 / 3, 1e-15);
  EXPECT_NEAR(r.hota[18], 2.0 / 3, 1e-15);
  // Identity at 0.5: a-x and b-y co-occur 5 times each (0.5 >= 0.5): everything is an IDTP.
  const IdentityResult id = identity_sequence(s);
  EXPECT_EQ(id.idtp, 10);
  EXPECT_EQ(id.idfn, 0);
  EXPECT_EQ(id.idfp, 0);
}

TEST(Hota, SequencesCombineWeightedByTruePositives) {
  const HotaResult switching = hota_sequence(single_object({0, 0, 1, 1, 0, 0}, 1.0));      // TP 6, AssA 5/9
  const HotaResult perfect = hota_sequence(single_object({0, 0, 0}, 1.0));                 // TP 3, AssA 1
  const HotaResult only_fp = hota_sequence(seq(0, 1, std::vector<F>(5, F{{}, {0}, {}})));  // FP 5
  const std::vector<HotaResult> all = {switching, perfect, only_fp};
  const HotaResult c = hota_combine_sequences(all);
  EXPECT_EQ(c.tp[0], 9);
  EXPECT_EQ(c.fp[0], 5);
  EXPECT_NEAR(c.ass_a[0], (5.0 / 9 * 6 + 3) / 9, 1e-15);  // 19/27
  EXPECT_NEAR(c.det_a[0], 9.0 / 14, 1e-15);
  EXPECT_NEAR(c.hota[0], std::sqrt(9.0 / 14 * 19.0 / 27), 1e-15);
  EXPECT_NEAR(c.loc_a[0], 1.0, 1e-15);

  const std::vector<IdentityResult> ids = {identity_sequence(single_object({0, 0, 1, 1, 0, 0}, 1.0)),
                                           identity_sequence(single_object({0, 0, 0}, 1.0))};
  const IdentityResult ci = identity_combine_sequences(ids);
  EXPECT_EQ(ci.idtp, 7);
  EXPECT_EQ(ci.idfn, 2);
  EXPECT_EQ(ci.idfp, 2);
  EXPECT_NEAR(ci.idf1, 7.0 / 9, 1e-15);
}

TEST(Hota, ClassAverageIsThePlainMeanOfTheClassFigures) {
  const std::vector<HotaResult> classes = {hota_sequence(single_object({0, 0, 1, 1, 0, 0}, 1.0)),
                                           hota_sequence(single_object({0, 0, 0}, 1.0))};
  const HotaResult m = hota_class_average(classes);
  EXPECT_EQ(m.tp[0], 9);
  EXPECT_NEAR(m.ass_a[0], (5.0 / 9 + 1) / 2, 1e-15);
  EXPECT_NEAR(m.hota[0], (std::sqrt(5.0 / 9) + 1) / 2, 1e-15);
  const std::vector<IdentityResult> ids = {identity_sequence(single_object({0, 0, 1, 1, 0, 0}, 1.0)),
                                           identity_sequence(single_object({0, 0, 0}, 1.0))};
  EXPECT_NEAR(identity_class_average(ids).idf1, (2.0 / 3 + 1) / 2, 1e-15);
}

TEST(Identity, PairsIdsForTheMostCommonFramesNotTheFirst) {
  // GT 0: tracker 0 for 2 frames, then tracker 1 for 3; GT 1: tracker 1 in 2 other frames. The best
  // one-to-one pairing is GT0-t1 (3) + nothing for GT1 (t1 is taken) = 3 against GT0-t0 (2) + GT1-t1 (2)
  // = 4: IDTP 4.
  const Sequence s = seq(2, 2,
                         {{{0}, {0}, {1.0}},
                          {{0}, {0}, {1.0}},
                          {{0}, {1}, {1.0}},
                          {{0}, {1}, {1.0}},
                          {{0}, {1}, {1.0}},
                          {{1}, {1}, {1.0}},
                          {{1}, {1}, {1.0}}});
  const IdentityResult id = identity_sequence(s);
  EXPECT_EQ(id.idtp, 4);
  EXPECT_EQ(id.idfn, 3);
  EXPECT_EQ(id.idfp, 3);
  EXPECT_NEAR(id.idf1, 4.0 / 7, 1e-15);
}

TEST(Identity, PairsBelowTheThresholdDoNotCount) {
  // Similarity 0.49 (1.02 m): a HOTA match at low alphas, never an IDTP.
  const IdentityResult id = identity_sequence(single_object({0, 0}, 0.49));
  EXPECT_EQ(id.idtp, 0);
  EXPECT_EQ(id.idfn, 2);
  EXPECT_EQ(id.idfp, 2);
  EXPECT_EQ(hota_sequence(single_object({0, 0}, 0.49)).tp[0], 2);
}

TEST(ExtraMetrics, SequencesUseTheDevkitBoxesAndTheScoreThreshold) {
  // GT car 0 at (t, 0); prediction 5 at 0.5 m (similarity 0.75), score 0.9; prediction 6 far, score 0.2;
  // prediction 7 at 1.5 m in frame 1 only (similarity 0.25), score 0.3.
  std::vector<Pt> gt, pred;
  for (int f = 0; f < 3; ++f) {
    gt.push_back({f, double(f), 0, 0});
    pred.push_back({f, f + 0.5, 0, 5, 0.9});
    pred.push_back({f, 50, 50, 6, 0.2});
  }
  pred.push_back({1, 1.0, 1.5, 7, 0.3});
  const SceneTracks scene = make_scene(3, gt, pred);
  const Sequence all = build_sequence(scene, ObjectClass::car, std::nullopt, 2.0);
  EXPECT_EQ(all.num_gt_ids, 1u);
  EXPECT_EQ(all.num_tracker_ids, 3u);
  ASSERT_EQ(all.frames[1].similarity.size(), 3u);
  EXPECT_NEAR(all.frames[1].similarity[0], 0.75, 1e-12);
  EXPECT_EQ(all.frames[1].similarity[1], 0.0);  // beyond 2 m
  EXPECT_NEAR(all.frames[1].similarity[2], 0.25, 1e-12);
  const Sequence kept = build_sequence(scene, ObjectClass::car, 0.5, 2.0);
  EXPECT_EQ(kept.num_tracker_ids, 1u);
  EXPECT_EQ(kept.num_tracker_dets(), 3u);
  EXPECT_EQ(build_sequence(scene, ObjectClass::truck, std::nullopt, 2.0).num_gt_dets(), 0u);

  // The devkit's best MOTA for car is at threshold 0.9 (the only TP score): HOTA sees track 5 alone.
  const std::vector<SceneTracks> scenes = {scene};
  const EvalConfig cfg = default_eval_config();
  const EvalResult r = evaluate_tracks(scenes, cfg);
  const ExtraMetrics m = compute_extra_metrics(scenes, r, cfg, true, 1);
  const auto& car = m.classes[class_index(ObjectClass::car)];
  ASSERT_TRUE(car.evaluated);
  ASSERT_TRUE(car.threshold.has_value());
  EXPECT_EQ(*car.threshold, 0.9);
  EXPECT_FALSE(m.classes[class_index(ObjectClass::truck)].evaluated);
  // Similarity 0.75: matched at alpha 0.05 ... 0.75 (15 thresholds), AssA 1 there.
  EXPECT_NEAR(extra_metric_value(car.hota, car.identity, 0), 15.0 / 19, 1e-12);  // HOTA
  EXPECT_EQ(car.identity.idtp, 3);
  EXPECT_DOUBLE_EQ(m.identity_mean.idf1, 1.0);  // the mean over the one evaluated class
  ASSERT_EQ(m.scenes.size(), 1u);
  EXPECT_TRUE(m.scenes[0].classes[class_index(ObjectClass::car)].evaluated);

  std::string json;
  append_extra_metrics_json(json, m, 1);
  EXPECT_NE(json.find("\"score_threshold\""), std::string::npos);
  EXPECT_NE(json.find("\"truck\": NaN"), std::string::npos);
  EXPECT_NE(format_extra_metrics_table(m).find("HOTA\tDETA\tASSA"), std::string::npos);
}

}  // namespace
}  // namespace scoretrack::eval
