// The scoretrack eval command: output files, console table, and bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "fake_nuscenes.hpp"

namespace scoretrack::eval {
namespace {

using namespace testing;

struct CliRun {
  int status;
  std::string out, err;
};

CliRun run_cli(const std::string& args, const TempDir& dir) {
  const auto out = dir.path() / "stdout.txt", err = dir.path() / "stderr.txt";
  const std::string cmd =
      std::string(SCORETRACK_BINARY) + " eval " + args + " > " + out.string() + " 2> " + err.string();
  const int rc = std::system(cmd.c_str());
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(out), slurp(err)};
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The 15.6 scene named scene-0103, so that the official mini_val split applies.
FakeDb mini_val_database() {
  FakeDb db = synthetic_database();
  db.scenes[0].name = "scene-0103";
  return db;
}

std::string base_args(const TempDir& dir, const std::string& results = "results.json") {
  return "--results " + (dir.path() / results).string() + " --dataroot " + dir.path().string() +
         " --version v1.0-mini --output-dir " + (dir.path() / "out").string();
}

TEST(EvalCli, WritesTheDevkitFilesAndPrintsTheTable) {
  TempDir dir;
  const FakeDb db = synthetic_database();
  db.write(dir.path() / "v1.0-mini");
  write_json(dir.path() / "results.json", synthetic_submission(db));
  const auto r = run_cli(base_args(dir) + " --split mysplit --per-scene --threads 2", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string summary = slurp(dir.path() / "out" / "metrics_summary.json");
  EXPECT_EQ(
      summary.rfind(
          "{\n  \"label_metrics\": {\n    \"amota\": {\n      \"bicycle\": 1.0,\n      \"bus\": NaN,", 0),
      0u)
      << summary.substr(0, 200);
  EXPECT_NE(summary.find("\n  \"amotp\": 0.3"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\n  \"tp\": 15.0,"), std::string::npos);
  EXPECT_NE(summary.find("\"cfg\": {\n    \"tracking_names\": [\n      \"bicycle\","), std::string::npos);
  EXPECT_NE(summary.find("\"faf\": 500,"), std::string::npos);  // config values as written
  EXPECT_NE(summary.find("\"meta\": {\n    \"use_camera\": false,"), std::string::npos);
  const std::string details = slurp(dir.path() / "out" / "metrics_details.json");
  EXPECT_EQ(details.rfind("{\n  \"bicycle\": {\n    \"confidence\": [\n      0.6,", 0), 0u)
      << details.substr(0, 100);
  // numpy dtypes as the devkit serialises them: bicycle reaches every recall target, so its counts stay
  // int64 ("gt": 4) while rates are floats ("faf": 0.0).
  const auto bicycle = details.substr(0, details.find("\"bus\""));
  EXPECT_NE(bicycle.find("\"gt\": [\n      4,"), std::string::npos) << bicycle;
  EXPECT_NE(bicycle.find("\"faf\": [\n      0.0,"), std::string::npos) << bicycle;
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / "metrics_per_scene.json"));
  EXPECT_NE(r.out.find("Per-class results:"), std::string::npos);
  EXPECT_NE(
      r.out.find(
          "\nbicycle \t1.000\t0.100\t1.000\t1.000\t4\t1.000\t0.100\t1\t0\t0.0\t4\t0\t0\t0\t0\t0.00\t0.00\n"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\nbus     \tnan\tnan"), std::string::npos);
  EXPECT_NE(r.out.find("AMOTA\t0.933\n"), std::string::npos);
  EXPECT_NE(r.out.find("GT\t5\n"), std::string::npos);
  EXPECT_NE(r.out.find("Eval time: "), std::string::npos);
}

// The devkit reads a prediction's optional num_pts and its zero-point filter drops boxes that say 0.
TEST(EvalCli, PredictionsThatSayZeroPointsAreRemoved) {
  const std::string full_car_row =
      "\ncar     \t1.000\t0.300\t1.000\t1.000\t6\t1.000\t0.300\t1\t0\t0.0\t6\t0\t0\t0\t0\t0.00\t0.00\n";
  for (const int pts : {5, 0}) {
    TempDir dir;
    const FakeDb db = synthetic_database();
    db.write(dir.path() / "v1.0-mini");
    auto sub = synthetic_submission(db);
    for (auto& [token, boxes] : sub["results"].items()) {
      for (auto& b : boxes) {
        if (b["tracking_id"] == "c1") b["num_pts"] = pts;
      }
    }
    write_json(dir.path() / "results.json", sub);
    const auto r = run_cli(base_args(dir) + " --split mysplit", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.find(full_car_row) != std::string::npos, pts != 0) << "num_pts " << pts << "\n" << r.out;
  }
}

// A submission written by Python's json.dump may hold NaN velocities (the devkit's own GT boxes do) and
// numeric tracking ids; the devkit evaluates it, and so do we, with the same numbers.
TEST(EvalCli, PythonWrittenNanVelocitiesAndNumericIdsAreAccepted) {
  TempDir dir;
  const FakeDb db = synthetic_database();
  db.write(dir.path() / "v1.0-mini");
  write_json(dir.path() / "results.json", synthetic_submission(db));
  const auto reference = run_cli(base_args(dir) + " --split mysplit", dir);
  ASSERT_EQ(reference.status, 0) << reference.err;
  auto sub = synthetic_submission(db);
  std::map<std::string, int> numeric;
  for (auto& [token, boxes] : sub["results"].items()) {
    for (auto& b : boxes) {
      const std::string id = b["tracking_id"];
      b["tracking_id"] = numeric.emplace(id, static_cast<int>(numeric.size())).first->second;
    }
  }
  std::string text = sub.dump();
  for (std::size_t at; (at = text.find("\"velocity\":[0,0]")) != std::string::npos;)
    text.replace(at, 16, "\"velocity\":[NaN,Infinity]");
  std::ofstream(dir.path() / "python.json") << text;
  const auto r = run_cli(base_args(dir, "python.json") + " --split mysplit", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto table = [](const std::string& out) { return out.substr(0, out.find("Eval time: ")); };
  EXPECT_EQ(table(r.out), table(reference.out));
}

void expect_failure_without_output(const CliRun& r, const TempDir& dir, const std::string& needle) {
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out" / "metrics_summary.json"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out" / "metrics_details.json"));
}

TEST(EvalCli, SampleMissingFromResultsIsRejected) {
  TempDir dir;
  const FakeDb db = mini_val_database();
  db.write(dir.path() / "v1.0-mini");
  auto sub = synthetic_submission(db);
  sub["results"].erase(db.sample_token(0, 3));
  write_json(dir.path() / "results.json", sub);
  expect_failure_without_output(run_cli(base_args(dir) + " --split mini_val", dir), dir,
                                db.sample_token(0, 3));
}

TEST(EvalCli, SampleOutsideTheSplitIsRejected) {
  TempDir dir;
  const FakeDb db = mini_val_database();
  db.write(dir.path() / "v1.0-mini");
  auto sub = synthetic_submission(db);
  sub["results"]["not-a-sample-of-mini-val"] = json::array();
  write_json(dir.path() / "results.json", sub);
  expect_failure_without_output(run_cli(base_args(dir) + " --split mini_val", dir), dir,
                                "not-a-sample-of-mini-val");
}

TEST(EvalCli, ExtraSamplesAreToleratedForCustomSplits) {
  TempDir dir;
  const FakeDb db = synthetic_database();
  db.write(dir.path() / "v1.0-mini");
  auto sub = synthetic_submission(db);
  sub["results"]["not-a-sample-of-mysplit"] = json::array();
  write_json(dir.path() / "results.json", sub);
  EXPECT_EQ(run_cli(base_args(dir) + " --split mysplit", dir).status, 0);
}

TEST(EvalCli, EmptyResultsAreRejected) {
  TempDir dir;
  const FakeDb db = mini_val_database();
  db.write(dir.path() / "v1.0-mini");
  json results = json::object();
  for (int k = 0; k < 6; ++k) results[db.sample_token(0, k)] = json::array();
  write_json(dir.path() / "results.json", json{{"meta", meta()}, {"results", results}});
  expect_failure_without_output(run_cli(base_args(dir) + " --split mini_val", dir), dir, "no box");
}

TEST(EvalCli, TooManyBoxesInASampleAreRejected) {
  TempDir dir;
  const FakeDb db = mini_val_database();
  db.write(dir.path() / "v1.0-mini");
  auto sub = synthetic_submission(db);
  for (int i = 0; i < 501; ++i) {
    sub["results"][db.sample_token(0, 1)].push_back(
        track_box(db.sample_token(0, 1), {0, 0, 0}, "x" + std::to_string(i), "car", 0.5));
  }
  write_json(dir.path() / "results.json", sub);
  expect_failure_without_output(run_cli(base_args(dir) + " --split mini_val", dir), dir, "500");
}

TEST(EvalCli, MissingMetaIsRejected) {
  TempDir dir;
  const FakeDb db = mini_val_database();
  db.write(dir.path() / "v1.0-mini");
  auto sub = synthetic_submission(db);
  sub.erase("meta");
  write_json(dir.path() / "results.json", sub);
  expect_failure_without_output(run_cli(base_args(dir) + " --split mini_val", dir), dir, "meta");
}

TEST(EvalCli, NanInResultsIsRejected) {
  TempDir dir;
  const FakeDb db = mini_val_database();
  db.write(dir.path() / "v1.0-mini");
  std::string text = synthetic_submission(db).dump();
  const auto pos = text.find("\"tracking_score\":0.8");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, std::string("\"tracking_score\":0.8").size(), "\"tracking_score\":NaN");
  std::ofstream(dir.path() / "results.json") << text;
  const auto r = run_cli(base_args(dir) + " --split mini_val", dir);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("results.json"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out" / "metrics_summary.json"));
}

TEST(EvalCli, MissingTableIsRejected) {
  TempDir dir;
  const FakeDb db = mini_val_database();
  db.write(dir.path() / "v1.0-mini");
  std::filesystem::remove(dir.path() / "v1.0-mini" / "instance.json");
  write_json(dir.path() / "results.json", synthetic_submission(db));
  expect_failure_without_output(run_cli(base_args(dir) + " --split mini_val", dir), dir, "instance.json");
}

TEST(EvalCli, OutputDirThatIsAFileIsRejectedBeforeLoading) {
  TempDir dir;
  const FakeDb db = mini_val_database();
  db.write(dir.path() / "v1.0-mini");
  write_json(dir.path() / "results.json", synthetic_submission(db));
  std::ofstream(dir.path() / "out") << "a file";
  const auto r = run_cli(base_args(dir) + " --split mini_val", dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--output-dir"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("exists and is not a directory"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("ground truth:"), std::string::npos) << "checked before the tables are read\n"
                                                            << r.err;
}

TEST(EvalCli, UnknownCompatModeIsRejected) {
  TempDir dir;
  const FakeDb db = synthetic_database();
  db.write(dir.path() / "v1.0-mini");
  write_json(dir.path() / "results.json", synthetic_submission(db));
  expect_failure_without_output(run_cli(base_args(dir) + " --split mysplit --motmetrics-compat 1.3", dir),
                                dir, "motmetrics-compat");
}

}  // namespace
}  // namespace scoretrack::eval
