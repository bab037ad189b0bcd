// End-to-end tests of `scoretrack track` through the real binary: exit codes, messages, outputs.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>

#include "../io/test_files.hpp"
#include "cli.hpp"

namespace {

using scoretrack::testing::CommandResult;
using scoretrack::testing::read_file;
using scoretrack::testing::run;
using scoretrack::testing::TempDir;

std::string box(const char* name, double x, double y, double vx, double vy, double score) {
  char b[512];
  std::snprintf(
      b, sizeof b,
      R"({"sample_token": "x", "translation": [%g, %g, 1], "size": [2, 4, 1.5], "rotation": [1, 0, 0, 0], )"
      R"("velocity": [%g, %g], "detection_name": "%s", "detection_score": %g, "attribute_name": ""})",
      x, y, vx, vy, name, score);
  return b;
}

// tracker.md section 2.6 as files, plus a second scene.
struct Sequence {
  TempDir dir;
  std::filesystem::path detections, frames;
  Sequence() {
    detections = dir.write(
        "det.json",
        "{\"results\": {\"f0\": [" + box("car", 10, 0, 10, 0, .9) + ", " + box("pedestrian", 0, 5, 0, 1, .6) +
            "], \"f1\": [" + box("car", 15.2, 0.1, 10, 0, .8) + ", " + box("pedestrian", 0.3, 5.6, 0, 1, .5) +
            ", " + box("pedestrian", 30, 30, 0, 0, .3) + "], \"f2\": [" +
            box("pedestrian", 0.1, 6.0, 0, 1, .55) + "], \"f3\": [" + box("car", 25.3, 0, 10, 0, .85) + ", " +
            box("barrier", 3, 3, 0, 0, .5) + "], \"g0\": [" + box("car", 10, 0, 10, 0, .9) +
            "]}, \"meta\": {\"use_camera\": false, \"use_lidar\": true, "
            "\"use_radar\": false, \"use_map\": false, \"use_external\": false}}");
    frames = dir.write("frames.json", R"({"frames": [
      {"token": "f0", "timestamp": 100.0, "first": true}, {"token": "f1", "timestamp": 100.5, "first": false},
      {"token": "f2", "timestamp": 101.0, "first": false}, {"token": "f3", "timestamp": 101.5, "first": false},
      {"token": "g0", "timestamp": 50.0, "first": true}, {"token": "g1", "timestamp": 50.5, "first": false}]})");
  }
  std::string args(const std::string& config, const std::string& out) const {
    return "track --detections " + detections.string() + " --frames " + frames.string() + " --config " +
           std::string(SCORETRACK_SOURCE_DIR) + "/configs/" + config + ".json --output " + out;
  }
};

TEST(TrackCommand, WritesTheReferencePartitionIntoTracks) {
  Sequence s;
  const auto out = (s.dir.path() / "tracks.json").string();
  const CommandResult r = run(s.args("centerpoint", out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(read_file(out));
  const auto& res = j["results"];
  ASSERT_EQ(res.size(), 6u);  // every frame present, g1 (no detections) as an empty list
  EXPECT_TRUE(res["g1"].empty());
  auto ids = [&](const char* f) {
    std::vector<std::string> v;
    for (const auto& b : res[f]) v.push_back(b["tracking_id"]);
    return v;
  };
  EXPECT_EQ(ids("f0"), (std::vector<std::string>{"1", "2"}));
  EXPECT_EQ(ids("f1"), (std::vector<std::string>{"1", "2", "3"}));
  EXPECT_EQ(ids("f2"), (std::vector<std::string>{"2"}));
  EXPECT_EQ(ids("f3"), (std::vector<std::string>{"1"}));  // the barrier is not a tracking class
  ASSERT_EQ(ids("g0").size(), 1u);
  EXPECT_EQ(std::set<std::string>({"1", "2", "3"}).count(ids("g0")[0]), 0u) << "ids are unique in the file";
  EXPECT_EQ(res["f1"][0]["tracking_score"], 0.8);
  EXPECT_EQ(res["f1"][0]["tracking_name"], "car");
  EXPECT_EQ(res["f1"][0]["sample_token"], "f1");
  EXPECT_EQ(j["meta"]["use_lidar"], true);
  EXPECT_NE(r.output.find("1 of 6 frames have no detections"), std::string::npos) << r.output;
}

TEST(TrackCommand, ScorePresetWritesRefinedScores) {
  Sequence s;
  const auto out = (s.dir.path() / "tracks.json").string();
  ASSERT_EQ(run(s.args("cbmot-score", out)).exit_code, 0);
  const auto j = nlohmann::json::parse(read_file(out));
  // Car matched in f1: 1 - (1 - 0.8)(1 - (0.9 - 0.2)) = 0.94 (gate 3 m: 0.224 m away).
  EXPECT_NEAR(j["results"]["f1"][0]["tracking_score"].get<double>(), 0.94, 1e-12);
}

TEST(TrackCommand, DumpConfigPrintsTheEffectiveConfigWithOverrides) {
  const CommandResult r = run("track --config " + std::string(SCORETRACK_SOURCE_DIR) +
                              "/configs/cbmot-score.json --decay 0.1 --max-distance car=2 --dump-config");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_DOUBLE_EQ(j["decay"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(j["max_distance"]["car"].get<double>(), 2.0);
  EXPECT_EQ(j["max_age"], 40);
}

TEST(TrackCommand, BadInputFailsWithFileAndPlaceAndLeavesNoOutput) {
  Sequence s;
  const auto out = s.dir.path() / "tracks.json";
  struct Case {
    std::string content, expected;
  };
  const std::vector<Case> cases = {
      {"", "empty file"},
      {R"({"results": {"f0": [)" + box("car", 1, 1, 0, 0, .5) + ", " + box("plane", 1, 1, 0, 0, .5) + "]}}",
       "sample f0, box 1: unknown class name \"plane\""},
      {R"({"results": {"f0": [], "zz": []}})", "sample zz: not in the frame list"},
      {R"({"results": {"f0": [], "f0": []}})", "duplicate sample token f0"},
      {R"({"results": {"f0": [{"translation": [1, 2, 3]}]}})", "sample f0, box 0: missing field"},
      {R"({"results": {"f0": [)", "unexpected end of file"},
  };
  for (const auto& c : cases) {
    const auto det = s.dir.write("bad.json", c.content);
    const CommandResult r = run("track --detections " + det.string() + " --frames " + s.frames.string() +
                                " --output " + out.string());
    EXPECT_NE(r.exit_code, 0) << c.content;
    EXPECT_NE(r.output.find("bad.json"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.content;
    for (const auto& e : std::filesystem::directory_iterator(s.dir.path())) {
      EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "temporary file left behind";
    }
  }
}

TEST(TrackCommand, ExtraSamplesCanBeIgnoredOnRequest) {
  Sequence s;
  const auto det = s.dir.write("extra.json", R"({"results": {"f0": [], "zz": []}})");
  const auto out = (s.dir.path() / "t.json").string();
  const CommandResult r = run("track --ignore-extra-samples --detections " + det.string() + " --frames " +
                              s.frames.string() + " --output " + out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("1 samples of"), std::string::npos) << r.output;
}

TEST(TrackCommand, UnknownConfigKeyIsAnError) {
  Sequence s;
  const auto cfg = s.dir.write("cfg.json", R"({"decay": 0.1, "colour": "red"})");
  const CommandResult r = run("track --config " + cfg.string() + " --dump-config");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("colour"), std::string::npos) << r.output;
}

TEST(TrackCommand, OutputKeepsAtMostTheLimitOfBoxesPerSampleByScore) {
  Sequence s;
  const auto out = (s.dir.path() / "t.json").string();
  const CommandResult r = run(s.args("centerpoint", out) + " --max-boxes-per-sample 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(read_file(out));
  ASSERT_EQ(j["results"]["f1"].size(), 2u);
  EXPECT_EQ(j["results"]["f1"][0]["tracking_score"], 0.8);
  EXPECT_EQ(j["results"]["f1"][1]["tracking_score"], 0.5);
  EXPECT_NE(r.output.find("1 boxes dropped in 1 samples"), std::string::npos) << r.output;
}

TEST(TrackCommand, DetectionScoresOutsideTheUnitIntervalAreRejected) {
  Sequence s;
  const auto det = s.dir.write("scores.json", R"({"results": {"f0": [)" + box("car", 1, 1, 0, 0, .5) + ", " +
                                                  box("car", 9, 9, 0, 0, 1.5) + "]}}");
  const auto out = s.dir.path() / "t.json";
  const CommandResult r = run("track --detections " + det.string() + " --frames " + s.frames.string() +
                              " --output " + out.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("sample f0, box 1: \"detection_score\" must be in [0, 1]"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(TrackCommand, ContradictoryOrIgnoredOptionsAreRefusedWithExitCode2) {
  Sequence s;
  const auto out = (s.dir.path() / "t.json").string();
  const std::pair<std::string, std::string> cases[] = {
      {s.args("centerpoint", out) + " --scenes scene-0001", "with --frames the frame list decides"},
      {s.args("centerpoint", out) + " --split val", "with --frames the frame list decides"},
      {s.args("centerpoint", out) + " --set preset=cbmot-score", "use --config cbmot-score"},
      {s.args("centerpoint", out) + " --meta use_sonar=true", "not a nuScenes meta key"},
      {s.args("centerpoint", out) + " --no-such-flag", "no-such-flag"},
      {s.args("centerpoint", (s.dir.path() / "missing" / "t.json").string()), "does not exist"},
      {s.args("centerpoint", s.dir.path().string()), "is a directory"},
      {s.args("centerpoint", out) + " --threads 2 --fuse " + s.detections.string(), "excludes"},
      {s.args("centerpoint", out) + " --threads 2 --write-training-pairs " + out + ".pairs", "excludes"},
      {"track --dataroot " + s.dir.path().string() + " --split val --scenes a --detections " +
           s.detections.string() + " --output " + out,
       "either --split or --scenes"},
  };
  for (const auto& [args, expected] : cases) {
    const CommandResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << args << "\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  }
}

TEST(TrackCommand, TheOutputDoesNotDependOnTheThreads) {
  Sequence s;
  std::string first;
  for (const char* threads : {"0", "1", "2", "5"}) {
    const auto out = (s.dir.path() / (std::string("t") + threads + ".json")).string();
    const CommandResult r = run(s.args("cbmot-score", out) + " --threads " + threads);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    if (first.empty()) first = read_file(out);
    EXPECT_EQ(read_file(out), first) << "--threads " << threads;
  }
}

TEST(TrackCommand, GlobalFlagsAreAcceptedAfterTheSubcommand) {
  Sequence s;
  const auto out = (s.dir.path() / "t.json").string();
  const CommandResult r = run(s.args("centerpoint", out) + " -q");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("[info]"), std::string::npos) << r.output;
}

TEST(TrackCommand, OutputClassesThatAreNotTrackedAreReported) {
  Sequence s;
  const auto out = (s.dir.path() / "t.json").string();
  const CommandResult r = run(s.args("centerpoint", out) + " --classes car --output-classes car,bus");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("output class bus is not among the tracked classes"), std::string::npos)
      << r.output;
}

// Two runs writing one output at once: the file is one whole run's output, never a mix of both. The
// data_samples detections make outputs of a few MB, written in many blocks.
TEST(TrackConcurrentWriters, TheOutputIsOneWholeRunsNeverAMix) {
  TempDir dir;
  const std::string samples = std::string(SCORETRACK_SOURCE_DIR) + "/data_samples";
  const auto cmd = [&](const std::string& config, const std::filesystem::path& out) {
    return std::string(SCORETRACK_BINARY) + " -q track --detections " + samples +
           "/detections.json --frames " + samples + "/frames_meta.json --config " + config + " --output " +
           out.string();
  };
  const auto a = dir.path() / "a.json", b = dir.path() / "b.json", both = dir.path() / "both.json";
  ASSERT_EQ(scoretrack::testing::run_shell(cmd("cbmot-score", a)).exit_code, 0);
  ASSERT_EQ(scoretrack::testing::run_shell(cmd("centerpoint", b)).exit_code, 0);
  const std::string out_a = read_file(a), out_b = read_file(b);
  ASSERT_NE(out_a, out_b);
  for (int round = 0; round < 3; ++round) {
    const auto r = scoretrack::testing::run_shell("(" + cmd("cbmot-score", both) + " & " +
                                                  cmd("centerpoint", both) + " & wait)");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string out = read_file(both);
    EXPECT_TRUE(out == out_a || out == out_b) << "round " << round << ": a mix of " << out.size() << " bytes";
    for (const auto& e : std::filesystem::directory_iterator(dir.path()))
      EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

}  // namespace
