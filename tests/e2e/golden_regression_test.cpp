// Golden regression on data_samples/: every preset is tracked and evaluated, the tracking output must be
// byte-identical to the committed digest and every metric equal to the committed value (1e-9). A change
// must be intentional: regenerate with SCORETRACK_UPDATE_GOLDENS=1 and commit the goldens with the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../io/test_files.hpp"
#include "cli.hpp"

namespace {

using scoretrack::testing::read_file;
using scoretrack::testing::run;
using scoretrack::testing::TempDir;

const std::string kSource = SCORETRACK_SOURCE_DIR;
const std::string kData = kSource + "/data_samples";
const std::string kGolden = kSource + "/tests/e2e/golden";

bool updating() {
  return std::getenv("SCORETRACK_UPDATE_GOLDENS") != nullptr;
}

std::string sha256(const std::string& path) {
  const auto r = scoretrack::testing::run_shell("sha256sum " + path);
  return r.output.substr(0, 64);
}

class GoldenRegression : public ::testing::TestWithParam<const char*> {};

nlohmann::json track_and_evaluate(const TempDir& dir, const std::string& preset) {
  const auto tracks = (dir.path() / ("tracks-" + preset + ".json")).string();
  // The fusion presets fuse with the simulated camera tracker's output (data_samples/camera_tracks.json).
  const std::string fuse = preset.ends_with("-fusion") ? " --fuse " + kData + "/camera_tracks.json" : "";
  const auto r = run("track --detections " + kData + "/detections.json --dataroot " + kData +
                     " --version v1.0-trainval --split val --config " + kSource + "/configs/" + preset +
                     ".json" + fuse + " --output " + tracks);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto eval_dir = (dir.path() / ("eval-" + preset)).string();
  const auto e = run("eval --results " + tracks + " --dataroot " + kData +
                     " --version v1.0-trainval --split val --output-dir " + eval_dir);
  EXPECT_EQ(e.exit_code, 0) << e.output;
  // The devkit writes undefined metrics as the bare token NaN, which is not JSON: read it as null.
  std::string text = read_file(eval_dir + "/metrics_summary.json");
  for (std::size_t at = text.find("NaN"); at != std::string::npos; at = text.find("NaN", at))
    text.replace(at, 3, "null");
  auto summary = nlohmann::json::parse(text);
  summary["tracks_sha256"] = sha256(tracks);
  return summary;
}

void expect_same_numbers(const nlohmann::json& got, const nlohmann::json& want, const std::string& where) {
  if (want.is_number()) {
    ASSERT_TRUE(got.is_number()) << where;
    EXPECT_NEAR(got.get<double>(), want.get<double>(), 1e-9) << where;
  } else if (want.is_object()) {
    for (const auto& [k, v] : want.items()) {
      ASSERT_TRUE(got.contains(k)) << where << "." << k;
      expect_same_numbers(got[k], v, where + "." + k);
    }
  } else {
    EXPECT_EQ(got, want) << where;
  }
}

TEST_P(GoldenRegression, TrackingOutputAndMetricsEqualTheGoldens) {
  const std::string preset = GetParam();
  TempDir dir;
  const auto summary = track_and_evaluate(dir, preset);
  const auto golden_path = kGolden + "/" + preset + ".json";
  nlohmann::json keep = {{"tracks_sha256", summary["tracks_sha256"]}};
  for (const char* k : {"amota", "amotp", "recall", "motar", "gt", "mota", "motp", "mt", "ml", "faf", "tp",
                        "fp", "fn", "ids", "frag", "tid", "lgd", "label_metrics"}) {
    if (summary.contains(k)) keep[k] = summary[k];
  }
  if (updating()) {
    std::ofstream(golden_path) << keep.dump(2) << "\n";
    GTEST_SKIP() << "golden written: " << golden_path;
  }
  const auto golden = nlohmann::json::parse(read_file(golden_path));
  EXPECT_EQ(summary["tracks_sha256"], golden["tracks_sha256"]) << "tracking output changed for " << preset;
  expect_same_numbers(summary, golden, preset);
}

INSTANTIATE_TEST_SUITE_P(Presets, GoldenRegression,
                         ::testing::Values("centerpoint", "cbmot-count", "cbmot-score", "scoretrack",
                                           "cbmot-fusion", "scoretrack-fusion"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n) c = c == '-' ? '_' : c;
                           return n;
                         });

// The paper's claim, as a regression check on our data: score refinement beats count-based termination.
TEST(GoldenRegression, ScoreRefinementBeatsCountBasedOnAmota) {
  TempDir dir;
  const auto count = track_and_evaluate(dir, "cbmot-count");
  const auto score = track_and_evaluate(dir, "cbmot-score");
  EXPECT_GT(score["amota"].get<double>(), count["amota"].get<double>());
}

}  // namespace
