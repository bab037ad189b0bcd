// End to end: the simulated OIS scenes through the scoretrack binary.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scoretrack/persist/ois_simulation.hpp"

namespace scoretrack::persist {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int run(const std::string& args, const fs::path& out) {
  const std::string cmd = std::string(SCORETRACK_BINARY) + " " + args + " > " +
                          (out / "stdout.txt").string() + " 2> " + (out / "stderr.txt").string();
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class PersistCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("persist_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    simulate_ois(dir_, 42);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string p(const char* name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(PersistCli, SimulatedScenesProduceAMapALogAndAReport) {
  ASSERT_EQ(run("persist --input " + p("ois_frames.json") + " --output " + p("map.json") + " --log " +
                    p("log.json") + " --config " + SCORETRACK_SOURCE_DIR + "/configs/ois.json --eval " +
                    p("ois_ground_truth.json") + " --eval-json " + p("eval.json"),
                dir_),
            0)
      << slurp(dir_ / "stderr.txt");
  const auto frames = nlohmann::json::parse(slurp(dir_ / "ois_frames.json"));
  const auto map = nlohmann::json::parse(slurp(dir_ / "map.json"));
  const auto log = nlohmann::json::parse(slurp(dir_ / "log.json"));
  const auto eval = nlohmann::json::parse(slurp(dir_ / "eval.json"));
  ASSERT_EQ(map["sequences"].size(), frames["sequences"].size());
  ASSERT_EQ(frames["sequences"].size(), 4u);
  for (std::size_t s = 0; s < frames["sequences"].size(); ++s) {
    const auto& in_frames = frames["sequences"][s]["frames"];
    const auto& log_frames = log["sequences"][s]["frames"];
    ASSERT_EQ(log_frames.size(), in_frames.size());
    std::size_t created = 0;
    for (std::size_t f = 0; f < in_frames.size(); ++f) {
      ASSERT_EQ(log_frames[f]["associations"].size(), in_frames[f]["detections"].size());
      for (const auto& a : log_frames[f]["associations"]) created += a["action"] == "created";
    }
    // Every created association is one map object, with ids 0..n-1.
    const auto& objects = map["sequences"][s]["objects"];
    ASSERT_EQ(objects.size(), created);
    for (std::size_t i = 0; i < objects.size(); ++i) {
      EXPECT_EQ(objects[i]["id"], i);
      EXPECT_GE(objects[i]["frames_seen"].get<int>(), 1);
      EXPECT_GT(objects[i]["s_obj"].get<double>(), 0.0);
      EXPECT_EQ(objects[i]["position"].size(), 3u);
    }
  }
  EXPECT_GT(eval["all"]["frames"].get<int>(), 500);
  EXPECT_EQ(eval["sequences"].size(), 4u);
  const std::string table = slurp(dir_ / "stdout.txt");
  EXPECT_NE(table.find("baseline"), std::string::npos) << table;
  EXPECT_NE(table.find("0.30-0.60"), std::string::npos) << table;
}

TEST_F(PersistCli, EvalReportsMapPurityAndAPresetIsTakenByName) {
  ASSERT_EQ(run("persist --input " + p("ois_frames.json") + " --eval " + p("ois_ground_truth.json") +
                    " --config ois-clean --eval-json " + p("eval.json") + " --output " + p("map.json") +
                    " --log " + p("log.json"),
                dir_),
            0)
      << slurp(dir_ / "stderr.txt");
  const auto eval = nlohmann::json::parse(slurp(dir_ / "eval.json"));
  ASSERT_TRUE(eval["purity"].is_object());
  EXPECT_EQ(eval["purity"]["true_objects"], 8);  // 3 chairs and the room's 5 objects
  std::size_t map_objects = 0;
  for (const auto& s : eval["sequences"]) map_objects += s["purity"]["map_objects"].get<std::size_t>();
  EXPECT_EQ(eval["purity"]["map_objects"].get<std::size_t>(), map_objects);
  const auto map = nlohmann::json::parse(slurp(dir_ / "map.json"));
  EXPECT_EQ(map["config"]["gate_3d"], "iou");
  std::size_t in_map = 0;
  for (const auto& s : map["sequences"]) in_map += s["objects"].size();
  EXPECT_EQ(in_map, map_objects);  // merged records are not written
  EXPECT_NE(slurp(dir_ / "stdout.txt").find("map purity"), std::string::npos);
}

TEST_F(PersistCli, APresetNameBesideAFolderOfThatNameIsThePresetAndEqualsItsFile) {
  // simulate --ois run in the folder it writes into leaves folders such as ois/ beside the inputs.
  fs::create_directories(dir_ / "ois-clean");
  const std::string input = " --input " + p("ois_frames.json") + " --log " + p("log.json");
  const std::string by_name = "cd " + dir_.string() + " && " + SCORETRACK_BINARY + " persist" + input +
                              " --config ois-clean --output " + p("by_name.json") + " 2>&1";
  ASSERT_EQ(std::system(by_name.c_str()), 0);
  ASSERT_EQ(run("persist" + input + " --config " + SCORETRACK_SOURCE_DIR +
                    "/configs/ois-clean.json --output " + p("by_file.json"),
                dir_),
            0)
      << slurp(dir_ / "stderr.txt");
  EXPECT_EQ(slurp(dir_ / "by_name.json"), slurp(dir_ / "by_file.json"));
  EXPECT_NE(run("persist" + input + " --config ois-cleen --output " + p("x.json"), dir_), 0);
  EXPECT_NE(slurp(dir_ / "stderr.txt").find("the persist presets are ois, ois-clean"), std::string::npos)
      << slurp(dir_ / "stderr.txt");
}

TEST_F(PersistCli, SimulateNoiseKnobsNeedOisAndARange) {
  EXPECT_EQ(run("simulate --out " + p("x") + " --centroid-noise-scale 2", dir_), 2);
  EXPECT_EQ(run("simulate --ois --out " + p("x") + " --odometry-drift -1", dir_), 2);
  EXPECT_FALSE(fs::exists(dir_ / "x" / "ois_frames.json"));
  ASSERT_EQ(
      run("simulate --ois --out " + p("y") + " --seed 42 --centroid-noise-scale 1 --odometry-drift 0.002",
          dir_),
      0);
  EXPECT_EQ(slurp(dir_ / "y" / "ois_frames.json"), slurp(dir_ / "ois_frames.json"));
}

TEST_F(PersistCli, SimulationIsDeterministicForASeed) {
  const std::string first = slurp(dir_ / "ois_frames.json");
  simulate_ois(dir_ / "again", 42);
  EXPECT_EQ(slurp(dir_ / "again" / "ois_frames.json"), first);
  EXPECT_EQ(slurp(dir_ / "again" / "ois_ground_truth.json"), slurp(dir_ / "ois_ground_truth.json"));
  simulate_ois(dir_ / "other", 43);
  EXPECT_NE(slurp(dir_ / "other" / "ois_frames.json"), first);
}

TEST_F(PersistCli, BadInputFailsWithThePlaceAndLeavesNoOutput) {
  std::string text = slurp(dir_ / "ois_frames.json");
  const auto at = text.find("\"score\": ", text.find("\"score\": ") + 1);  // the second detection
  text.replace(at, 9, "\"score\": -");
  std::ofstream(dir_ / "bad.json") << text;
  EXPECT_EQ(run("persist --input " + p("bad.json") + " --output " + p("map.json") + " --log " + p("log.json"),
                dir_),
            3);
  const std::string err = slurp(dir_ / "stderr.txt");
  EXPECT_NE(err.find("bad.json"), std::string::npos) << err;
  EXPECT_NE(err.find("frame 1 detection 0"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir_ / "map.json"));
  EXPECT_FALSE(fs::exists(dir_ / "log.json"));
}

TEST_F(PersistCli, BadConfigIsAConfigError) {
  std::ofstream(dir_ / "cfg.json") << R"({"iou_treshold": 0.5})";
  EXPECT_EQ(run("persist --input " + p("ois_frames.json") + " --output " + p("map.json") + " --config " +
                    p("cfg.json"),
                dir_),
            2);
  EXPECT_NE(slurp(dir_ / "stderr.txt").find("iou_treshold"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "map.json"));
}

TEST_F(PersistCli, BadGroundTruthLeavesNoOutput) {
  std::ofstream(dir_ / "gt.json") << R"({"sequences": [{"name": "room", "objects": []}]})";
  EXPECT_NE(run("persist --input " + p("ois_frames.json") + " --output " + p("map.json") + " --eval " +
                    p("gt.json"),
                dir_),
            0);
  EXPECT_NE(slurp(dir_ / "stderr.txt").find("gt.json"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "map.json"));
}

TEST_F(PersistCli, EveryParameterAndOutputPathIsCheckedBeforeTheMapIsWritten) {
  const std::string base = "persist --input " + p("ois_frames.json") + " --output " + p("map.json") + " ";
  const std::string eval = "--eval " + p("ois_ground_truth.json") + " ";
  const std::pair<std::string, std::string> cases[] = {
      {eval + "--bins 1,x", "--bins"},
      {eval + "--bins 2,1", "increasing"},
      {eval + "--bins 1", "two edges"},
      {"--bins 1,2", "--bins needs --eval"},
      {"--log " + p("missing/log.json"), "--log"},
      {"--log " + dir_.string(), "is a directory"},
      {eval + "--eval-json " + p("missing/eval.json"), "--eval-json"},
  };
  for (const auto& [flags, message] : cases) {
    EXPECT_EQ(run(base + flags, dir_), 2) << flags;
    const std::string err = slurp(dir_ / "stderr.txt");
    EXPECT_NE(err.find(message), std::string::npos) << flags << ": " << err;
    EXPECT_FALSE(fs::exists(dir_ / "map.json")) << flags;
  }
  EXPECT_EQ(run("persist --input " + p("ois_frames.json") + " --output " + p("missing/map.json"), dir_), 2);
  EXPECT_NE(slurp(dir_ / "stderr.txt").find("--output"), std::string::npos);
}

}  // namespace
}  // namespace scoretrack::persist
