// An interrupt request (what SIGINT/SIGTERM become in the CLI) stops track_file mid-run with
// Interrupted, its threads joined and no file left in the output directory.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>

#include "../io/test_files.hpp"
#include "scoretrack/core/interrupt.hpp"
#include "scoretrack/io/frames.hpp"
#include "scoretrack/tracking/track_file.hpp"

namespace {

TEST(TrackInterrupt, RequestMidRunThrowsInterruptedAndLeavesNoOutput) {
  const std::filesystem::path samples = std::filesystem::path(SCORETRACK_SOURCE_DIR) / "data_samples";
  const auto frames = scoretrack::io::read_frames_meta(samples / "frames_meta.json");
  ASSERT_GT(frames.size(), 40u);
  scoretrack::testing::TempDir out;
  scoretrack::tracking::TrackRunOptions options;
  std::size_t seen = 0;
  options.progress = [&](std::size_t done, std::size_t) {
    seen = done;
    if (done == 20) scoretrack::request_interrupt(SIGTERM);
  };
  try {
    scoretrack::tracking::track_file(*scoretrack::tracking::preset("cbmot-score"),
                                     samples / "detections.json", frames, out.path() / "tracks.json",
                                     options);
    ADD_FAILURE() << "expected Interrupted";
  } catch (const scoretrack::Interrupted& e) {
    EXPECT_EQ(e.signal(), SIGTERM);
  }
  scoretrack::clear_interrupt();
  EXPECT_LT(seen, frames.size());
  EXPECT_TRUE(std::filesystem::is_empty(out.path()));
}

}  // namespace
