#include "scoretrack/tracking/score_update.hpp"

#include <gtest/gtest.h>

namespace scoretrack::tracking {
namespace {

TEST(ScoreUpdate, MultiplicationIsOneMinusProductOfComplements) {
  EXPECT_DOUBLE_EQ(fuse_scores(ScoreUpdate::multiplication, 0.5, 0.4), 0.7);
  EXPECT_DOUBLE_EQ(fuse_scores(ScoreUpdate::multiplication, 0.0, 0.3), 0.3);
  EXPECT_GE(fuse_scores(ScoreUpdate::multiplication, 0.2, 0.9), 0.9);
}

TEST(ScoreUpdate, ParallelAdditionMatchesFormulaAndIsOneWhenBothAreOne) {
  EXPECT_NEAR(fuse_scores(ScoreUpdate::parallel_addition, 0.5, 0.4), 1 - (0.5 * 0.6) / 1.1, 1e-15);
  EXPECT_DOUBLE_EQ(fuse_scores(ScoreUpdate::parallel_addition, 1.0, 1.0), 1.0);
}

TEST(ScoreUpdate, AdditionIsClippedToOne) {
  EXPECT_DOUBLE_EQ(fuse_scores(ScoreUpdate::addition, 0.5, 0.4), 0.9);
  EXPECT_DOUBLE_EQ(fuse_scores(ScoreUpdate::addition, 0.7, 0.6), 1.0);
}

TEST(ScoreUpdate, MaxKeepsTheLarger) {
  EXPECT_DOUBLE_EQ(fuse_scores(ScoreUpdate::max, 0.5, 0.4), 0.5);
  EXPECT_DOUBLE_EQ(fuse_scores(ScoreUpdate::max, 0.1, 0.4), 0.4);
}

TEST(ScoreUpdate, ParsesShortAndReferenceNames) {
  EXPECT_EQ(parse_score_update("mul"), ScoreUpdate::multiplication);
  EXPECT_EQ(parse_score_update("multiplication"), ScoreUpdate::multiplication);
  EXPECT_EQ(parse_score_update("parallel_addition"), ScoreUpdate::parallel_addition);
  EXPECT_EQ(parse_score_update("add"), ScoreUpdate::addition);
  EXPECT_EQ(parse_score_update("max"), ScoreUpdate::max);
  EXPECT_EQ(parse_score_update("learned"), ScoreUpdate::learned);
  EXPECT_EQ(parse_score_update("nn"), ScoreUpdate::learned);  // CBMOT's --score_update nn
  EXPECT_FALSE(parse_score_update("neural").has_value());
}

}  // namespace
}  // namespace scoretrack::tracking
