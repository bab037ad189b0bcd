// eval --extra-metrics / --render-curves and scoretrack compare, run through the binary.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "fake_nuscenes.hpp"
#include "scoretrack/eval/eval_config.hpp"
#include "scoretrack/eval/summary_compare.hpp"

namespace scoretrack::eval {
namespace {

using namespace testing;

struct CliRun {
  int status;
  std::string out, err;
};

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CliRun run(const std::string& args, const TempDir& dir, const std::string& env = "") {
  const auto out = dir.path() / "stdout.txt", err = dir.path() / "stderr.txt";
  const std::string cmd =
      env + " " + std::string(SCORETRACK_BINARY) + " " + args + " > " + out.string() + " 2> " + err.string();
  const int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(out), slurp(err)};
}

std::string eval_args(const TempDir& dir, const std::string& out) {
  return "eval --results " + (dir.path() / "results.json").string() + " --dataroot " + dir.path().string() +
         " --version v1.0-mini --split mysplit --output-dir " + (dir.path() / out).string();
}

void write_database(const TempDir& dir) {
  const FakeDb db = synthetic_database();
  db.write(dir.path() / "v1.0-mini");
  write_json(dir.path() / "results.json", synthetic_submission(db));
}

// metrics_summary.json without its eval_time line and the extra_metrics key.
std::string devkit_part(std::string s) {
  const auto t = s.find("\"eval_time\"");
  s.erase(t, s.find('\n', t) - t);
  const auto e = s.find(",\n  \"extra_metrics\"");
  if (e != std::string::npos) s = s.substr(0, e) + "\n}";
  return s;
}

// Width and height from a PNG's IHDR chunk (0 x 0 if it is not a PNG).
std::pair<unsigned, unsigned> png_size(const std::filesystem::path& p) {
  const std::string d = slurp(p);
  if (d.size() < 24 || d.compare(1, 3, "PNG") != 0) return {0, 0};
  const auto be = [&](std::size_t o) {
    return (unsigned(static_cast<unsigned char>(d[o])) << 24) |
           (unsigned(static_cast<unsigned char>(d[o + 1])) << 16) |
           (unsigned(static_cast<unsigned char>(d[o + 2])) << 8) |
           unsigned(static_cast<unsigned char>(d[o + 3]));
  };
  return {be(16), be(20)};
}

TEST(EvalExtraMetrics, AddsItsOwnKeyAndLeavesTheDevkitOutputAlone) {
  TempDir dir;
  write_database(dir);
  const CliRun plain = run(eval_args(dir, "plain"), dir);
  ASSERT_EQ(plain.status, 0) << plain.err;
  const CliRun extra = run(eval_args(dir, "extra") + " --extra-metrics --per-scene", dir);
  ASSERT_EQ(extra.status, 0) << extra.err;
  const std::string summary = slurp(dir.path() / "extra" / "metrics_summary.json");
  EXPECT_EQ(devkit_part(summary), devkit_part(slurp(dir.path() / "plain" / "metrics_summary.json")));
  EXPECT_EQ(slurp(dir.path() / "extra" / "metrics_details.json"),
            slurp(dir.path() / "plain" / "metrics_details.json"));
  EXPECT_EQ(plain.out.find("HOTA"), std::string::npos);
  EXPECT_NE(extra.out.find("HOTA\tDETA\tASSA"), std::string::npos) << extra.out;
  EXPECT_NE(extra.out.find("scene-9001"), std::string::npos);

  std::string clean = summary;  // the devkit's bare NaN tokens are not JSON
  for (auto pos = clean.find("NaN"); pos != std::string::npos; pos = clean.find("NaN", pos))
    clean.replace(pos, 3, "null");
  const json j = json::parse(clean);
  ASSERT_TRUE(j.contains("extra_metrics")) << summary;
  const json& lm = j["extra_metrics"]["label_metrics"];
  // 15.6: car c1 follows I1 at 0.3 m (similarity 0.85) in all six frames: a perfect track at the low
  // alphas, no match at 0.90 and 0.95.
  const json& car_hota = j["extra_metrics"]["per_alpha"]["hota"]["car"];
  EXPECT_EQ(car_hota[0].get<double>(), 1.0);
  EXPECT_EQ(car_hota[17].get<double>(), 0.0);
  EXPECT_EQ(lm["idf1"]["car"].get<double>(), 1.0);
  EXPECT_EQ(lm["idtp"]["car"].get<double>(), 6);
  // The pedestrian changes id after three of its six frames (p1 -> p2): IDTP 3, IDF1 3 / (3 + 1.5 + 1.5).
  EXPECT_NEAR(lm["idf1"]["pedestrian"].get<double>(), 0.5, 1e-12);
  EXPECT_TRUE(lm["hota"]["bus"].is_null());  // no GT: NaN, as in the devkit
  EXPECT_EQ(j["extra_metrics"]["score_threshold"]["car"].get<double>(), 0.8);
  const std::string scenes = slurp(dir.path() / "extra" / "metrics_per_scene.json");
  EXPECT_NE(scenes.find("\"extra_metrics\""), std::string::npos);
}

TEST(EvalRenderCurves, WritesOnePngPerMetricAndTheSummary) {
  TempDir dir;
  write_database(dir);
  const auto plots = dir.path() / "plots";
  const CliRun r = run(eval_args(dir, "out") + " --render-curves " + plots.string(), dir,
                       "SCORETRACK_SCRIPTS_DIR=" + std::string(SCORETRACK_SOURCE_DIR) + "/scripts");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* m : {"motar", "motp", "mota", "recall", "mt", "ml", "faf", "tp", "fp", "fn", "ids", "frag",
                        "tid", "lgd"}) {
    const auto p = plots / (std::string(m) + ".png");
    ASSERT_TRUE(std::filesystem::is_regular_file(p)) << p;
    EXPECT_GT(std::filesystem::file_size(p), 1000u);
    EXPECT_EQ(png_size(p), std::make_pair(750u, 500u)) << p;
  }
  EXPECT_EQ(png_size(plots / "summary.png"), std::make_pair(750u, 1750u));
}

TEST(EvalRenderCurves, MissingMatplotlibIsOneClearLineBeforeAnyWork) {
  TempDir dir;
  write_database(dir);
  const CliRun r =
      run(eval_args(dir, "out") + " --render-curves " + (dir.path() / "plots").string(), dir,
          "SCORETRACK_PYTHON=/bin/false SCORETRACK_SCRIPTS_DIR=" + std::string(SCORETRACK_SOURCE_DIR) +
              "/scripts");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("apt-get install python3-matplotlib"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out" / "metrics_summary.json"));
}

// No staging folder of a failed side output is left beside its destination.
void expect_no_staging_left(const std::filesystem::path& dir) {
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_FALSE(e.path().filename().string().starts_with(".scoretrack-staging-")) << e.path();
}

// An interpreter that reports matplotlib as present and runs scripts with python3 (the scripts below
// stand in for the plotting ones and need no matplotlib).
std::string fake_python_env(const TempDir& dir, const std::string& script_name, const std::string& script) {
  const auto scripts = dir.path() / "fake_scripts";
  std::filesystem::create_directories(scripts);
  std::ofstream(scripts / script_name) << script;
  const auto python = dir.path() / "fake_python";
  std::ofstream(python) << "#!/bin/sh\nif [ \"$1\" = -c ]; then exit 0; fi\nexec python3 \"$@\"\n";
  std::filesystem::permissions(python, std::filesystem::perms::owner_all);
  return "SCORETRACK_PYTHON=" + python.string() + " SCORETRACK_SCRIPTS_DIR=" + scripts.string();
}

// A plotting script that draws one picture, then fails the way a full disk makes matplotlib fail.
const char* kFullDiskScript = R"(import sys, os
out = sys.argv[sys.argv.index("--out") + 1]
open(os.path.join(out, "motar.png"), "w").write("partial")
sys.stderr.write("Traceback (most recent call last):\n  File x, line 1\n")
sys.stderr.write("OSError: [Errno 28] No space left on device: 'motp.png'\n")
sys.exit(1)
)";

TEST(EvalSideOutputs, BadPathsAreRefusedBeforeAnyWork) {
  TempDir dir;
  write_database(dir);
  std::ofstream(dir.path() / "a_file") << "x";
  const std::pair<std::string, std::string> cases[] = {
      {" --events " + (dir.path() / "a_file" / "events.json").string(), "--events"},
      {" --events " + dir.path().string(), "is a directory"},
      {" --render-curves " + (dir.path() / "a_file").string(), "--render-curves"},
      {" --render-curves " + (dir.path() / "a_file" / "sub").string(), "is not a directory"},
  };
  for (const auto& [flags, message] : cases) {
    const CliRun r = run(eval_args(dir, "out") + flags, dir, fake_python_env(dir, "render_curves.py", ""));
    EXPECT_EQ(r.status, 2) << flags << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << flags << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "out")) << flags;
  }
  if (::geteuid() != 0) {  // root writes anywhere
    std::filesystem::create_directories(dir.path() / "ro");
    std::filesystem::permissions(dir.path() / "ro",
                                 std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    const CliRun r = run(eval_args(dir, "out") + " --events " + (dir.path() / "ro" / "e.json").string(), dir);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("not writable"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "out"));
    std::filesystem::permissions(dir.path() / "ro", std::filesystem::perms::owner_all);
  }
}

TEST(EvalOptions, ASplitGivenWithScenesIsRefusedNotIgnored) {
  TempDir dir;
  write_database(dir);
  const CliRun r = run(eval_args(dir, "out") + " --scenes scene-9001", dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("either --split or --scenes"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out"));
}

TEST(EvalSideOutputs, AnEventsFileInAFolderStillToBeCreatedIsWritten) {
  TempDir dir;
  write_database(dir);
  const auto events = dir.path() / "out" / "events" / "events.json";
  const CliRun r = run(eval_args(dir, "out") + " --events " + events.string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / "metrics_summary.json"));
  EXPECT_EQ(json::parse(slurp(events))["format"], "scoretrack-events/2");
}

TEST(EvalSideOutputs, AFailingCurveScriptLeavesNothingOfTheRunAndNamesPathAndReason) {
  TempDir dir;
  write_database(dir);
  const auto plots = dir.path() / "plots";
  const auto events = dir.path() / "events.json";
  const CliRun r =
      run(eval_args(dir, "out") + " --events " + events.string() + " --render-curves " + plots.string(), dir,
          fake_python_env(dir, "render_curves.py", kFullDiskScript));
  EXPECT_EQ(r.status, 1) << r.err;
  std::string last = r.err;
  while (!last.empty() && last.back() == '\n') last.pop_back();
  last = last.substr(last.rfind('\n') == std::string::npos ? 0 : last.rfind('\n') + 1);
  EXPECT_NE(last.find("--render-curves " + plots.string()), std::string::npos) << r.err;
  EXPECT_NE(last.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("Traceback"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out" / "metrics_summary.json"));
  EXPECT_FALSE(std::filesystem::exists(events));
  EXPECT_FALSE(std::filesystem::exists(plots));
  expect_no_staging_left(dir.path());
}

TEST(EvalEvents, ListEveryMatchMissFalsePositiveAndSwitchWithPositions) {
  TempDir dir;
  write_database(dir);
  const auto events = dir.path() / "events.json";
  const CliRun r = run(eval_args(dir, "out") + " --events " + events.string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(slurp(events));
  EXPECT_EQ(j["format"], "scoretrack-events/2");
  EXPECT_EQ(j["classes"]["car"]["threshold"].get<double>(), 0.8);
  ASSERT_EQ(j["scenes"].size(), 1u);
  const json& frames = j["scenes"][0]["frames"];
  ASSERT_EQ(frames.size(), 6u);
  std::map<std::string, int> counts;
  int car_matches = 0;
  for (const auto& f : frames) {
    for (const auto& e : f["events"]) {
      ++counts[e["type"].get<std::string>()];
      if (e["class"] == "car" && e["type"] == "match") {
        ++car_matches;
        EXPECT_EQ(e["track"], "c1");
        EXPECT_NEAR(e["distance"].get<double>(), 0.3, 1e-6);
        EXPECT_NEAR(e["track_xy"][0].get<double>() - e["gt_xy"][0].get<double>(), 0.3, 1e-9);
        // The database's boxes: GT 1.8 x 4.5 m, predictions 1 x 1 m, identity rotations.
        EXPECT_EQ(e["gt_wl"], json::array({1.8, 4.5}));
        EXPECT_EQ(e["track_wl"], json::array({1.0, 1.0}));
        EXPECT_EQ(e["gt_yaw"].get<double>(), 0.0);
        EXPECT_EQ(e["track_yaw"].get<double>(), 0.0);
      }
      if (e["type"] == "switch") {
        EXPECT_EQ(e["class"], "pedestrian");
        EXPECT_EQ(e["track"], "p2");
        EXPECT_EQ(e["previous_track"], "p1");
        EXPECT_EQ(f["index"], 3);
      }
    }
  }
  // The devkit's counts of 15.6: TP 15, IDS 1, FP 0, FN 0 (over bicycle, car and pedestrian).
  EXPECT_EQ(car_matches, 6);
  EXPECT_EQ(counts["match"], 15);
  EXPECT_EQ(counts["switch"], 1);
  EXPECT_EQ(counts["fp"], 0);
  EXPECT_EQ(counts["fn"], 0);
  EXPECT_NEAR(frames[2]["ego_xy"][0].get<double>(), 110.0, 1e-12);
}

TEST(Render, WritesAPicturePerFrameAndTheSceneSummary) {
  TempDir dir;
  write_database(dir);
  const auto out = dir.path() / "pics";
  const CliRun r = run("render --results " + (dir.path() / "results.json").string() + " --dataroot " +
                           dir.path().string() + " --version v1.0-mini --split mysplit --scene scene-9001 " +
                           "--frames 1:4 --out " + out.string(),
                       dir, "SCORETRACK_SCRIPTS_DIR=" + std::string(SCORETRACK_SOURCE_DIR) + "/scripts");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"scene-9001_001.png", "scene-9001_002.png", "scene-9001_003.png"}) {
    EXPECT_EQ(png_size(out / f), std::make_pair(800u, 800u)) << f;
    EXPECT_GT(std::filesystem::file_size(out / f), 5000u);
  }
  EXPECT_FALSE(std::filesystem::exists(out / "scene-9001_000.png"));
  EXPECT_EQ(png_size(out / "scene-9001_summary.png"), std::make_pair(1000u, 1000u));
  const CliRun bad =
      run("render --results " + (dir.path() / "results.json").string() + " --dataroot " +
              dir.path().string() + " --version v1.0-mini --split mysplit --scene nope --out " + out.string(),
          dir, "SCORETRACK_SCRIPTS_DIR=" + std::string(SCORETRACK_SOURCE_DIR) + "/scripts");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("nope"), std::string::npos);
}

// A metrics_summary.json with the devkit's keys (NaN tokens included) and the given overall figures.
void write_summary(const std::filesystem::path& p, double amota, double mota, double ids) {
  std::string s = "{\n  \"label_metrics\": {";
  bool first = true;
  for (const auto m : kMetricNames) {
    s += std::string(first ? "" : ",") + "\n    \"" + std::string(m) +
         "\": {\"car\": " + (m == "amota" ? std::to_string(amota) : "1.0") + ", \"bus\": NaN}";
    first = false;
  }
  s += "\n  },\n  \"eval_time\": 0.1";
  for (const auto m : kMetricNames) {
    const double v = m == "amota" ? amota : m == "mota" ? mota : m == "ids" ? ids : 1.0;
    s += ",\n  \"" + std::string(m) + "\": " + (m == "lgd" ? std::string("NaN") : std::to_string(v));
  }
  s += ",\n  \"meta\": {}\n}\n";
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << s;
}

TEST(Compare, PassesWithinToleranceAndWritesJunit) {
  TempDir dir;
  write_summary(dir.path() / "new" / "metrics_summary.json", 0.700, 0.600, 104);
  write_summary(dir.path() / "base" / "metrics_summary.json", 0.703, 0.600, 100);
  const auto junit = dir.path() / "report.xml";
  const CliRun r =
      run("compare " + (dir.path() / "new" / "metrics_summary.json").string() + " " +
              (dir.path() / "base" / "metrics_summary.json").string() + " --junit " + junit.string(),
          dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("worse"), std::string::npos) << r.out;  // amota and ids are worse, within tolerance
  EXPECT_NE(r.out.find("3 of 3 checked metrics within tolerance"), std::string::npos) << r.out;
  const std::string xml = slurp(junit);
  EXPECT_NE(xml.find("tests=\"3\" failures=\"0\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("name=\"amota\""), std::string::npos);
}

TEST(Compare, ListsTheOverallMetricsInTheDevkitsOrder) {
  TempDir dir;
  write_summary(dir.path() / "new" / "metrics_summary.json", 0.700, 0.600, 104);
  write_summary(dir.path() / "base" / "metrics_summary.json", 0.703, 0.600, 100);
  const CliRun r = run("compare " + (dir.path() / "new" / "metrics_summary.json").string() + " " +
                           (dir.path() / "base" / "metrics_summary.json").string(),
                       dir);
  ASSERT_EQ(r.status, 0) << r.err;
  std::size_t last = 0;
  for (const auto m : kMetricNames) {
    const std::size_t at = r.out.find("all                    " + std::string(m) + " ");
    ASSERT_NE(at, std::string::npos) << m << "\n" << r.out;
    EXPECT_GT(at, last) << m << " is out of the devkit's order:\n" << r.out;
    last = at;
  }
}

TEST(Compare, FailsBeyondToleranceWithStatusOne) {
  TempDir dir;
  write_summary(dir.path() / "new" / "metrics_summary.json", 0.690, 0.610, 106);
  write_summary(dir.path() / "base" / "metrics_summary.json", 0.700, 0.600, 100);
  const auto junit = dir.path() / "report.xml";
  const CliRun r =
      run("compare " + (dir.path() / "new" / "metrics_summary.json").string() + " " +
              (dir.path() / "base" / "metrics_summary.json").string() + " --junit " + junit.string(),
          dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("amota"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ids"), std::string::npos) << r.err;  // 106 > 100 + 5 %
  const std::string xml = slurp(junit);
  EXPECT_NE(xml.find("failures=\"2\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<failure"), std::string::npos);
  // mota got better: a custom tolerance on it alone passes.
  const CliRun m = run("compare " + (dir.path() / "new" / "metrics_summary.json").string() + " " +
                           (dir.path() / "base" / "metrics_summary.json").string() + " --tolerance mota=0",
                       dir);
  EXPECT_EQ(m.status, 0) << m.err;
}

TEST(Compare, BadInputExitsWithTwo) {
  TempDir dir;
  write_summary(dir.path() / "base" / "metrics_summary.json", 0.7, 0.6, 100);
  const std::string base = (dir.path() / "base" / "metrics_summary.json").string();
  EXPECT_EQ(run("compare " + (dir.path() / "missing.json").string() + " " + base, dir).status, 2);
  std::ofstream(dir.path() / "broken.json") << "{\"label_metrics\": ";
  const CliRun broken = run("compare " + (dir.path() / "broken.json").string() + " " + base, dir);
  EXPECT_EQ(broken.status, 2);
  EXPECT_NE(broken.err.find("broken.json"), std::string::npos) << broken.err;
  EXPECT_EQ(run("compare " + base + " " + base + " --tolerance hota=0.01", dir).status, 2);  // not in files
  EXPECT_EQ(run("compare " + base + " " + base + " --tolerance nonsense=1", dir).status, 2);
  EXPECT_EQ(run("compare " + base + " " + base + " --tolerance amota=x", dir).status, 2);
}

// write_summary() with the overall "amota" replaced by the devkit's bare NaN token.
void write_summary_with_nan_amota(const std::filesystem::path& p) {
  write_summary(p, 0.5, 0.6, 100);
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  const auto at = s.find("\"amota\": 0.5", s.find("\"eval_time\""));
  ASSERT_NE(at, std::string::npos) << s;
  s.replace(at, std::string("\"amota\": 0.500000").size(), "\"amota\": NaN");
  std::ofstream(p) << s;
}

TEST(Compare, NanInTheBaselineFailsUnlessAllowed) {
  TempDir dir;
  write_summary(dir.path() / "new" / "metrics_summary.json", 0.700, 0.600, 100);
  write_summary_with_nan_amota(dir.path() / "base" / "metrics_summary.json");
  const std::string args = "compare " + (dir.path() / "new" / "metrics_summary.json").string() + " " +
                           (dir.path() / "base" / "metrics_summary.json").string();
  const CliRun r = run(args, dir);
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("amota"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("NaN"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("amota      0.7000          nan        [ok]"), std::string::npos) << r.out;
  const CliRun allowed = run(args + " --allow-nan", dir);
  EXPECT_EQ(allowed.status, 0) << allowed.err;
}

TEST(Compare, NanInTheNewRunFailsUnlessAllowed) {
  TempDir dir;
  write_summary_with_nan_amota(dir.path() / "new" / "metrics_summary.json");
  write_summary(dir.path() / "base" / "metrics_summary.json", 0.700, 0.600, 100);
  const std::string args = "compare " + (dir.path() / "new" / "metrics_summary.json").string() + " " +
                           (dir.path() / "base" / "metrics_summary.json").string();
  EXPECT_EQ(run(args, dir).status, 1);
  EXPECT_EQ(run(args + " --allow-nan", dir).status, 0);
  // A NaN in a metric that is not checked (lgd is NaN in both) does not fail.
  EXPECT_EQ(run(args + " --tolerance mota=0", dir).status, 0);
}

TEST(Compare, ReadsTheSummaryInsideEvalOutputFolders) {
  TempDir dir;
  write_summary(dir.path() / "new" / "metrics_summary.json", 0.690, 0.600, 100);
  write_summary(dir.path() / "base" / "metrics_summary.json", 0.700, 0.600, 100);
  const CliRun r =
      run("compare " + (dir.path() / "new").string() + " " + (dir.path() / "base").string(), dir);
  EXPECT_EQ(r.status, 1) << r.err;  // amota worse by 0.01: the folders' summaries were read
  EXPECT_NE(r.err.find("amota"), std::string::npos) << r.err;
  std::filesystem::create_directories(dir.path() / "empty");
  const CliRun e =
      run("compare " + (dir.path() / "empty").string() + " " + (dir.path() / "base").string(), dir);
  EXPECT_EQ(e.status, 2);
  EXPECT_NE(e.err.find("empty: a folder without metrics_summary.json"), std::string::npos) << e.err;
}

TEST(Compare, AnUnwritableJunitPathIsRefusedBeforeTheComparison) {
  TempDir dir;
  write_summary(dir.path() / "base" / "metrics_summary.json", 0.7, 0.6, 100);
  const std::string base = (dir.path() / "base" / "metrics_summary.json").string();
  const CliRun r =
      run("compare " + base + " " + base + " --junit " + (dir.path() / "no" / "r.xml").string(), dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--junit"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("Overall"), std::string::npos) << r.out;
}

TEST(Compare, AJunitPathNamingAnInputIsRefusedAndTheInputKept) {
  TempDir dir;
  write_summary(dir.path() / "new" / "metrics_summary.json", 0.7, 0.6, 100);
  write_summary(dir.path() / "base" / "metrics_summary.json", 0.7, 0.6, 100);
  std::ofstream(dir.path() / "new" / "metrics_per_scene.json") << "{}";
  const std::string fresh = (dir.path() / "new").string(), base = (dir.path() / "base").string();
  const std::string before = slurp(dir.path() / "base" / "metrics_summary.json");
  for (const std::string& junit : {base + "/metrics_summary.json", fresh + "/metrics_per_scene.json",
                                   fresh + "/../new/metrics_summary.json"}) {
    const CliRun r = run("compare " + fresh + " " + base + " --junit " + junit, dir);
    EXPECT_EQ(r.status, 2) << junit;
    EXPECT_NE(r.err.find("--junit"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("input"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("Overall"), std::string::npos) << r.out;
  }
  EXPECT_EQ(slurp(dir.path() / "base" / "metrics_summary.json"), before);
  EXPECT_EQ(slurp(dir.path() / "new" / "metrics_per_scene.json"), "{}");
}

TEST(Compare, ToleranceSyntax) {
  const auto t = parse_tolerances("amota=0.005,ids=5%");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].metric, "amota");
  EXPECT_FALSE(t[0].relative);
  EXPECT_TRUE(t[1].relative);
  EXPECT_EQ(t[1].value, 5);
  EXPECT_EQ(metric_direction("ids"), -1);
  EXPECT_EQ(metric_direction("hota"), 1);
}

std::string render_args(const TempDir& dir, const std::filesystem::path& out) {
  return "render --results " + (dir.path() / "results.json").string() + " --dataroot " + dir.path().string() +
         " --version v1.0-mini --split mysplit --scene scene-9001 --out " + out.string();
}

TEST(Render, BadFramesAndClassesAreRefusedBeforeTheEvaluation) {
  TempDir dir;
  write_database(dir);
  const auto out = dir.path() / "pics";
  const std::string env = fake_python_env(dir, "render_scene.py", "import sys\nsys.exit(0)\n");
  const std::pair<std::string, std::string> cases[] = {
      {"--frames 4:1", "reversed"},
      {"--frames 2:2", "empty"},
      {"--frames a:3", "integers"},
      {"--frames 3", "A:B"},
      {"--frames 1:2:3", "A:B"},
      {"--frames -1:3", "integers"},
      {"--frames 0:99", "0 to 5"},
      {"--frames 7:", "0 to 5"},
      {"--class barrier", "tracking class"},
      {"--class spaceship", "tracking class"},
      {"--class bus", "not evaluated"},
  };
  for (const auto& [flags, message] : cases) {
    const CliRun r = run(render_args(dir, out) + " " + flags, dir, env);
    EXPECT_EQ(r.status, 2) << flags << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << flags << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << flags;
  }
  std::ofstream(dir.path() / "a_file") << "x";
  const CliRun r = run(render_args(dir, dir.path() / "a_file"), dir, env);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
}

TEST(Render, AFailingPictureScriptLeavesNoEventsFileOrPictures) {
  TempDir dir;
  write_database(dir);
  const auto out = dir.path() / "pics";
  const CliRun r = run(render_args(dir, out), dir, fake_python_env(dir, "render_scene.py", kFullDiskScript));
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("render --out " + out.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  expect_no_staging_left(dir.path());
}

// A plotting script that draws one picture and closes with the line the real scripts print: the folder
// named is --shown-as (where scoretrack moves the pictures), else where it drew them.
const char* kClosingLineScript = R"(import sys, os
out = sys.argv[sys.argv.index("--out") + 1]
shown = sys.argv[sys.argv.index("--shown-as") + 1] if "--shown-as" in sys.argv else out
open(os.path.join(out, "scene-9001_summary.png"), "w").write("png")
print("wrote 1 PNG to %s" % shown)
)";

TEST(Render, TheClosingLineNamesOutNotTheStagingFolder) {
  TempDir dir;
  write_database(dir);
  const auto out = dir.path() / "pics";
  const CliRun r =
      run(render_args(dir, out), dir, fake_python_env(dir, "render_scene.py", kClosingLineScript));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "wrote 1 PNG to " + out.string() + "\n");
  EXPECT_TRUE(std::filesystem::is_regular_file(out / "scene-9001_summary.png"));
}

TEST(EvalRenderCurves, TheClosingLineNamesTheFolderNotTheStagingFolder) {
  TempDir dir;
  write_database(dir);
  const auto plots = dir.path() / "plots";
  const CliRun r = run(eval_args(dir, "out") + " --render-curves " + plots.string(), dir,
                       fake_python_env(dir, "render_curves.py", kClosingLineScript));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("wrote 1 PNG to " + plots.string() + "\n"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find(".scoretrack-staging"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace scoretrack::eval
