// `track --fuse` and `fuse` as a user runs them, on a small simulated set, and their bad-input errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "../io/test_files.hpp"
#include "cli.hpp"

namespace {

using scoretrack::testing::read_file;
using scoretrack::testing::run;
using scoretrack::testing::TempDir;

const std::string kSource = SCORETRACK_SOURCE_DIR;

class FusionCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    const auto r = run("simulate --out " + data() +
                       " --scenes 2 --seed 5 --samples-per-scene 6 --boxes-per-sample 40 "
                       "--camera-tracks");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::string data() { return (dir_->path() / "sim").string(); }
  static std::string camera() { return data() + "/camera_tracks.json"; }
  std::string track_fuse(const std::string& camera_file, const std::string& output,
                         const std::string& extra = "") {
    return "track --detections " + data() + "/detections.json --frames " + data() +
           "/frames_meta.json --config " + kSource + "/configs/cbmot-fusion.json --fuse " + camera_file +
           " --output " + output + " " + extra;
  }
  // Writes a copy of the camera file with `from` replaced by `to` (first occurrence after `after`).
  std::string corrupt(const std::string& name, const std::string& from, const std::string& to,
                      std::size_t after = 0) {
    std::string text = read_file(camera());
    const auto at = text.find(from, after);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    return tmp_.write(name, text).string();
  }
  void expect_bad_input(const std::string& camera_file, const std::string& needle) {
    const auto out = (tmp_.path() / "out.json").string();
    const auto r = run(track_fuse(camera_file, out));
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find(camera_file), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(needle), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out));
    std::size_t lines = 0;
    for (char c : r.output) lines += c == '\n';
    EXPECT_EQ(lines, 1u) << r.output;
  }
  static TempDir* dir_;
  TempDir tmp_;
};

TempDir* FusionCli::dir_ = nullptr;

TEST_F(FusionCli, TrackAndFuseWritesAFusedSubmissionWithCbmotsMeta) {
  const auto out = (tmp_.path() / "fused.json").string();
  const auto r = run(track_fuse(camera(), out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(read_file(out));
  EXPECT_EQ(j["meta"]["use_camera"], true);  // main.py 279-285
  EXPECT_EQ(j["meta"]["use_lidar"], true);
  EXPECT_EQ(j["results"].size(), 12u);
  const auto e = run("eval --results " + out + " --dataroot " + data() +
                     " --version v1.0-trainval --split val "
                     "--output-dir " +
                     (tmp_.path() / "eval").string());
  EXPECT_EQ(e.exit_code, 0) << e.output;
}

TEST_F(FusionCli, FuseCombinesTwoTrackingSubmissions) {
  const auto lidar = (tmp_.path() / "lidar.json").string();
  ASSERT_EQ(run("track --detections " + data() + "/detections.json --frames " + data() +
                "/frames_meta.json --config cbmot-score --output " + lidar)
                .exit_code,
            0);
  for (const char* method : {"cbmot", "union-max", "intersection"}) {
    const auto out = (tmp_.path() / (std::string(method) + ".json")).string();
    const auto r = run("fuse --tracks " + lidar + " --with " + camera() + " --frames " + data() +
                       "/frames_meta.json --fusion-method " + method + " --output " + out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(nlohmann::json::parse(read_file(out))["results"].size(), 12u);
  }
}

TEST_F(FusionCli, TrackFuseWithTheKalmanTrackerEqualsTrackThenFuseByteForByte) {
  // The Kalman tracker hands the fusion the boxes it writes, so the one-pass pipeline and the two
  // commands give the same file (scoretrack-fusion: the scoretrack preset, then the cbmot fusion).
  const std::string frames = " --frames " + data() + "/frames_meta.json";
  const auto one_pass = (tmp_.path() / "one_pass.json").string();
  const auto kalman = (tmp_.path() / "kalman.json").string();
  const auto two_pass = (tmp_.path() / "two_pass.json").string();
  auto r = run("track --detections " + data() + "/detections.json" + frames +
               " --config scoretrack-fusion --fuse " + camera() + " --output " + one_pass);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run("track --detections " + data() + "/detections.json" + frames + " --config " + kSource +
          "/configs/scoretrack.json --output " + kalman);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run("fuse --tracks " + kalman + " --with " + camera() + frames + " --config " + kSource +
          "/configs/scoretrack-fusion.json --output " + two_pass);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_file(one_pass), read_file(two_pass));
  EXPECT_NE(read_file(one_pass), read_file(kalman));  // the camera changed something
}

TEST_F(FusionCli, ACameraFileMissingASampleIsBadInput) {
  std::string text = read_file(camera());
  const auto frames = nlohmann::json::parse(read_file(data() + "/frames_meta.json"));
  const std::string token = frames["frames"][3]["token"];
  const auto at = text.find("\"" + token + "\": [");
  const auto end = text.find("}], ", at) + 4;  // the sample's array and its separator
  text.erase(at, end - at);
  expect_bad_input(tmp_.write("missing.json", text).string(), "sample " + token);
}

TEST_F(FusionCli, UnknownClassMissingFieldNanAndTruncationAreBadInput) {
  expect_bad_input(corrupt("class.json", "\"tracking_name\": \"car\"", "\"tracking_name\": \"spaceship\""),
                   ", box ");
  expect_bad_input(corrupt("field.json", "\"tracking_score\": ", "\"tracking_scor\": "), "missing field");
  expect_bad_input(corrupt("nan.json", "\"translation\": [", "\"translation\": [NaN, "), ", box ");
  std::string text = read_file(camera());
  text.resize(text.size() / 2);
  expect_bad_input(tmp_.write("truncated.json", text).string(), "end of file");
}

TEST_F(FusionCli, SamplesOutsideTheFrameListAreAnErrorUnlessIgnored) {
  const auto extra = corrupt("extra.json", "{\"results\": {", "{\"results\": {\"not-a-sample\": [], ");
  expect_bad_input(extra, "not-a-sample");
  const auto out = (tmp_.path() / "ok.json").string();
  const auto r = run(track_fuse(extra, out, "--ignore-extra-samples"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST_F(FusionCli, AFusionConfigWithoutCameraTrackletsIsAUsageError) {
  const auto out = (tmp_.path() / "out.json").string();
  const auto r = run("track --detections " + data() + "/detections.json --frames " + data() +
                     "/frames_meta.json --config cbmot-fusion --output " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(FusionCli, FusionFlagsAndSetReachTheConfig) {
  const auto r =
      run("track --config cbmot-fusion --decay2 0.3 --star false --set fusion.v_weight=0.5 "
          "--fusion-max-distance car=2 --relink none --dump-config");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  EXPECT_EQ(j["fusion"]["decay2"], 0.3);
  EXPECT_EQ(j["fusion"]["star"], false);
  EXPECT_EQ(j["fusion"]["v_weight"], 0.5);
  EXPECT_EQ(j["fusion"]["max_distance"]["car"], 2.0);
  EXPECT_EQ(j["fusion"]["relink"], "none");
}

// A 10 MB token in the error line of any reader of the fusion stage would flood the terminal and the logs.
TEST_F(FusionCli, EveryFusionReaderQuotesOnlyAnExcerptOfAHugeToken) {
  const std::string huge(10 << 20, 'x');
  const auto with_huge = [&](const std::string& name, const std::string& file) {
    std::string text = read_file(file);
    const auto at = text.find('{', text.find("\"results\""));
    EXPECT_NE(at, std::string::npos) << file;
    text.insert(at + 1, "\"" + huge + "\": [], ");
    return tmp_.write(name, text).string();
  };
  const auto expect_excerpt = [&](const scoretrack::testing::CommandResult& r, const std::string& file) {
    EXPECT_EQ(r.exit_code, 3) << r.output.substr(0, 400);
    EXPECT_LT(r.output.size(), 1000u) << r.output.substr(0, 400);
    EXPECT_NE(r.output.find(file), std::string::npos) << r.output.substr(0, 400);
    EXPECT_NE(r.output.find("(10485760 bytes)"), std::string::npos) << r.output.substr(0, 400);
  };
  const auto out = (tmp_.path() / "out.json").string();
  // track --fuse: the camera file (the second source).
  const auto camera_file = with_huge("huge_camera.json", camera());
  expect_excerpt(run(track_fuse(camera_file, out)), camera_file);
  // track: the detections.
  const auto dets = with_huge("huge_dets.json", data() + "/detections.json");
  expect_excerpt(
      run("track --detections " + dets + " --frames " + data() + "/frames_meta.json --output " + out), dets);
  // fuse: --tracks (the first source) and --with (the second).
  const auto lidar = (tmp_.path() / "lidar.json").string();
  ASSERT_EQ(run("track --detections " + data() + "/detections.json --frames " + data() +
                "/frames_meta.json --config cbmot-score --output " + lidar)
                .exit_code,
            0);
  const auto huge_lidar = with_huge("huge_lidar.json", lidar);
  const std::string frames = " --frames " + data() + "/frames_meta.json --output " + out;
  expect_excerpt(run("fuse --tracks " + huge_lidar + " --with " + camera() + frames), huge_lidar);
  expect_excerpt(run("fuse --tracks " + lidar + " --with " + camera_file + frames), camera_file);
  EXPECT_FALSE(std::filesystem::exists(out));
}

// A frame list whose token the camera file lacks: the frame list's token is quoted as an excerpt too.
TEST_F(FusionCli, AMissingSampleWithAHugeTokenIsQuotedAsAnExcerpt) {
  const std::string huge(1 << 20, 'y');
  auto frames = nlohmann::json::parse(read_file(data() + "/frames_meta.json"));
  auto dets = nlohmann::json::parse(read_file(data() + "/detections.json"));
  const std::string token = frames["frames"][0]["token"];
  frames["frames"][0]["token"] = huge;
  dets["results"][huge] = dets["results"][token];
  dets["results"].erase(token);
  const auto frames_file = tmp_.write("frames.json", frames.dump()).string();
  const auto dets_file = tmp_.write("dets.json", dets.dump()).string();
  const auto out = (tmp_.path() / "out.json").string();
  const auto r =
      run("track --detections " + dets_file + " --frames " + frames_file + " --config " + kSource +
          "/configs/cbmot-fusion.json --fuse " + camera() + " --output " + out + " --ignore-extra-samples");
  EXPECT_EQ(r.exit_code, 3) << r.output.substr(0, 400);
  EXPECT_LT(r.output.size(), 1000u) << r.output.substr(0, 400);
  EXPECT_NE(r.output.find("(1048576 bytes)"), std::string::npos) << r.output.substr(0, 400);
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
