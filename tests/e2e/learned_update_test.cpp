// The learned score update from the command line: CBMOT's training pairs (`track --write-training-pairs`),
// `learn-update`, and tracking with the model (`--score-update learned`, preset cbmot-learned-fusion).
#include <gtest/gtest.h>

#include <filesystem>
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
const std::string kSmallModel = kSource + "/tests/tracking/data/score_model_small.json";
// Written by CBMOT's tracker.py with main.py's loop (--max_age 3 --Lidar_traindata True, Results.sh line 1)
// on data_samples, its ground truth built by main.py's save_first_frame from the same tables.
const std::string kCbmotPairs = kSource + "/tests/e2e/data/cbmot_train_data_2input.json";

std::string track_args(const std::string& config, const std::string& out) {
  return "track --detections " + kData + "/detections.json --frames " + kData +
         "/frames_meta.json --config " + config + " --output " + out;
}

std::size_t lines(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(LearnedUpdateCli, TrainingPairsEqualCbmotsFileOnTheShippedSamples) {
  TempDir tmp;
  const auto pairs = (tmp.path() / "train_data_2input.json").string();
  // The frames from the tables (--dataroot --split val): data_samples/frames_meta.json's order.
  const auto r = run("track --detections " + kData + "/detections.json --dataroot " + kData +
                     " --split val --config cbmot-count --output " + (tmp.path() / "t.json").string() +
                     " --write-training-pairs " + pairs);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string want = read_file(kCbmotPairs);
  ASSERT_GT(want.size(), 10000u);
  EXPECT_EQ(read_file(pairs), want);
}

TEST(LearnedUpdateCli, TrainingPairsNeedTheGroundTruth) {
  TempDir tmp;
  const auto r = run(track_args("cbmot-count", (tmp.path() / "t.json").string()) +
                     " --write-training-pairs " + (tmp.path() / "p.json").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--dataroot"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "t.json"));
}

TEST(LearnedUpdateCli, LearnUpdateIsDeterministicForASeed) {
  TempDir tmp;
  const auto a = (tmp.path() / "a.json").string(), b = (tmp.path() / "b.json").string(),
             c = (tmp.path() / "c.json").string();
  const std::string base = "-q learn-update --pairs " + kCbmotPairs + " --epochs 5 ";
  ASSERT_EQ(run(base + "--seed 3 --threads 1 --out " + a).exit_code, 0);
  ASSERT_EQ(run(base + "--seed 3 --threads 2 --out " + b).exit_code, 0);
  ASSERT_EQ(run(base + "--seed 4 --out " + c).exit_code, 0);
  EXPECT_EQ(read_file(a), read_file(b));  // the thread count changes nothing
  EXPECT_NE(read_file(a), read_file(c));
  // The model is one --score-model takes.
  const auto r = run(track_args("cbmot-score", (tmp.path() / "t.json").string()) +
                     " --score-update learned " + "--score-model " + a);
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(LearnedUpdateCli, IsotonicTableIsMonotoneAndTracks) {
  TempDir tmp;
  const auto m = (tmp.path() / "iso.json").string();
  ASSERT_EQ(
      run("-q learn-update --method isotonic --bins 10 --pairs " + kCbmotPairs + " --out " + m).exit_code, 0);
  const auto j = nlohmann::json::parse(read_file(m));
  const auto& v = j["table"]["values"];
  ASSERT_EQ(v.size(), 11u);
  for (std::size_t r = 0; r < 11; ++r) {
    for (std::size_t c = 0; c < 11; ++c) {
      if (r) EXPECT_LE(v[r - 1][c].get<double>(), v[r][c].get<double>());
      if (c) EXPECT_LE(v[r][c - 1].get<double>(), v[r][c].get<double>());
    }
  }
  EXPECT_LT(v[0][0].get<double>(), v[10][10].get<double>());
  const auto r = run(track_args("cbmot-score", (tmp.path() / "t.json").string()) +
                     " --score-update learned " + "--score-model " + m);
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(LearnedUpdateCli, PresetTakesTheModelAsAParameter) {
  TempDir tmp;
  const auto out = (tmp.path() / "t.json").string();
  const std::string fuse = " --fuse " + kData + "/camera_tracks.json";
  auto r = run(track_args("cbmot-learned-fusion", out) + fuse);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--score-model"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  r = run(track_args("cbmot-learned-fusion", out) + fuse + " --score-model " + kSmallModel);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto learned = read_file(out);
  r = run(track_args(kSource + "/configs/cbmot-learned-fusion.json", out) + fuse + " --score-model " +
          kSmallModel);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_file(out), learned);
  r = run(track_args("cbmot-fusion", out) + fuse + " --decay 0 --max-age 6");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(read_file(out), learned);
}

TEST(LearnedUpdateCli, SweepsOverModelFiles) {
  TempDir tmp;
  const auto table = (tmp.path() / "table.json").string();
  ASSERT_EQ(run("-q learn-update --method isotonic --pairs " + kCbmotPairs + " --out " + table).exit_code, 0);
  const auto config =
      tmp.write("learned.json",
                R"({"preset": "cbmot-score", "score_update": "learned", "decay": 0, "max_age": 6})")
          .string();
  const auto out = (tmp.path() / "sweep").string();
  const auto r =
      run("-q sweep --detections " + kData + "/detections.json --dataroot " + kData + " --config " + config +
          " --grid score_model=" + kSmallModel + "," + table + " --jobs 1 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = read_file(out + "/results.csv");
  EXPECT_NE(csv.find("\n0," + kSmallModel + ","), std::string::npos) << csv.substr(0, 300);
  EXPECT_NE(csv.find("\n1," + table + ","), std::string::npos) << csv.substr(0, 300);
}

TEST(LearnedUpdateCli, BadModelFilesAreOneLineErrorsNamingTheFile) {
  TempDir tmp;
  const auto out = (tmp.path() / "t.json").string();
  const auto truncated = tmp.write("truncated.json", read_file(kSmallModel).substr(0, 300)).string();
  std::string text = read_file(kSmallModel);
  text.replace(text.find("\"in\": 2"), 7, "\"in\": 3");
  const auto shape = tmp.write("shape.json", text).string();
  for (const auto& model : {std::string("/nonexistent/model.json"), truncated, shape}) {
    const auto r = run(track_args("cbmot-score", out) + " --score-update learned --score-model " + model);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(model), std::string::npos) << r.output;
    EXPECT_EQ(lines(r.output), 1u) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

// Writes `text` to DIR/NAME and returns the path.
std::string write_pairs(const TempDir& dir, const std::string& name, const std::string& text) {
  const auto p = dir.path() / name;
  std::ofstream(p) << text;
  return p.string();
}

const char* kTwoPairs = R"({"data": [[[0.5,0.5],1.0],[[0.2,0.3],0.0]]})";

TEST(LearnUpdateCli, ParametersAndTheOutputAreCheckedBeforeThePairsAreRead) {
  TempDir tmp;
  const auto pairs = write_pairs(tmp, "ok.json", kTwoPairs);
  const auto out = (tmp.path() / "m.json").string();
  for (const std::string& args :
       {"--out " + tmp.path().string(),  // an existing folder
        "--out " + (tmp.path() / "none" / "m.json").string(), "--out " + out + " --epochs 0",
        "--out " + out + " --threads 0", "--out " + out + " --threads -1", "--out " + out + " --threads 5",
        "--out " + out + " --threads 100000", "--out " + out + " --seed -1",
        "--out " + out + " --method isotonic --bins 0", "--out " + out + " --method isotonic --bins 1001",
        "--out " + out + " --method tree"}) {
    const auto r = run("learn-update --pairs " + pairs + " " + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_EQ(r.output.find("pairs, "), std::string::npos) << args << ": read the pairs first\n" << r.output;
    EXPECT_EQ(r.output.find("epoch 0:"), std::string::npos) << args << "\n" << r.output;
    EXPECT_EQ(lines(r.output), 1u) << args << "\n" << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(LearnUpdateCli, PairScoresOutsideZeroToOneAreRefusedNamingThePairBeforeTraining) {
  TempDir tmp;
  const auto big = write_pairs(tmp, "bigp.json", R"({"data": [[[0.1,0.2],0],[[1e39,0.5],1.0]]})");
  auto r = run("learn-update --pairs " + big + " --out " + (tmp.path() / "m.json").string() + " --epochs 3");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("bigp.json: data[1][0][0]: the track score must be a number in [0, 1]"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("epoch"), std::string::npos) << r.output;
  const auto neg = write_pairs(tmp, "neg.json", R"({"data": [[[0.1,-3],0],[[0.5,0.5],1.0]]})");
  r = run("learn-update --pairs " + neg + " --out " + (tmp.path() / "m.json").string() +
          " --method isotonic");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("neg.json: data[0][0][1]: the detection score must be a number in [0, 1]"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "m.json"));
}

TEST(LearnUpdateCli, BothMethodsRefusePairsOfOneLabel) {
  TempDir tmp;
  const auto one = write_pairs(tmp, "one.json", R"({"data": [[[0.5,0.5],1.0]]})");
  for (const char* method : {"--epochs 2", "--method isotonic"}) {
    const auto r = run("learn-update --pairs " + one + " --out " + (tmp.path() / "m.json").string() + " " +
                       std::string(method));
    EXPECT_EQ(r.exit_code, 2) << method << "\n" << r.output;
    EXPECT_NE(r.output.find("the training pairs need both labels (1 positive, 0 negative)"),
              std::string::npos)
        << method << "\n"
        << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "m.json"));
}

}  // namespace
