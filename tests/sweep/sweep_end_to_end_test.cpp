// The sweep over a small simulated dataset: in-memory runs, the CLI's files, resume, shards, best.json.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "scoretrack/eval/tracking_results.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/io/directory_lock.hpp"
#include "scoretrack/sweep/input_fingerprint.hpp"
#include "scoretrack/sweep/per_class_selection.hpp"
#include "scoretrack/sweep/results_files.hpp"
#include "scoretrack/sweep/sweep_inputs.hpp"
#include "scoretrack/sweep/sweep_runner.hpp"
#include "sweep_test_support.hpp"

namespace scoretrack::sweep {
namespace {

using testing::data_flags;
using testing::fresh_dir;
using testing::read_bytes;
using testing::run_cli;
using testing::simulated_data;

const SweepInputs& inputs() {
  static const SweepInputs in = load_sweep_inputs({.detections = simulated_data() / "detections.json",
                                                   .dataroot = simulated_data(),
                                                   .version = "v1.0-trainval",
                                                   .split = "val",
                                                   .eval_config = {},
                                                   .camera = {},
                                                   .gt_cache = {},
                                                   .on_ground_truth = nullptr});
  return in;
}

ParameterGrid small_grid() {
  return make_grid(*tracking::preset("cbmot-score"),
                   {parse_axis("decay=0.1:0.3:0.1"), parse_axis("score_update=mul,max"),
                    parse_axis("max_distance.car=2,4")},
                   100);
}

std::vector<std::uint64_t> all_indices(const ParameterGrid& g) {
  std::vector<std::uint64_t> v;
  for (std::uint64_t i = 0; i < g.size(); ++i) v.push_back(i);
  return v;
}

std::string lines(const std::vector<SweepRow>& rows) {
  std::string s;
  for (const auto& r : rows) s += to_jsonl_line(r);
  return s;
}

TEST(SweepInMemory, DetectionsAreLoadedForEveryFrameOfTheSplit) {
  const auto& in = inputs();
  EXPECT_EQ(in.gt.scenes.size(), 3u);
  EXPECT_EQ(in.detections.size(), 30u);
  EXPECT_EQ(in.detections.stats().frames_without_detections, 0u);
  EXPECT_GT(in.detections.stats().boxes, 300u);
}

TEST(SweepInMemory, ResultsDoNotDependOnTheJobCount) {
  const auto grid = small_grid();
  const auto data = inputs().data();
  SweepRunOptions one, three;
  one.jobs = 1;
  three.jobs = 3;
  const auto a = run_configurations(data, grid, all_indices(grid), one);
  const auto b = run_configurations(data, grid, all_indices(grid), three);
  ASSERT_EQ(a.rows.size(), grid.size());
  EXPECT_EQ(lines(a.rows), lines(b.rows));
  // The grid does something: not every configuration scores the same.
  std::set<double> amotas;
  for (const auto& r : a.rows) amotas.insert(r.metric(eval::Metric::amota));
  EXPECT_GT(amotas.size(), 1u);
}

TEST(SweepInMemory, InMemoryTrackingMatchesTheTrackCommandAndFileEvaluation) {
  // The sweep's in-memory path and `scoretrack track` + loading the file must score identically.
  const auto dir = fresh_dir("track_parity");
  const auto config = small_grid().config(3);
  io::write_file_atomically(dir / "c.json", tracking::to_json(config).dump());
  const auto r = run_cli("track --config " + (dir / "c.json").string() + " --detections " +
                         (simulated_data() / "detections.json").string() + " --frames " +
                         (simulated_data() / "frames_meta.json").string() + " --output " +
                         (dir / "tracks.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto& in = inputs();
  const auto from_file =
      eval::evaluate(in.gt, eval::load_tracking_results(dir / "tracks.json", in.gt, in.eval_config),
                     in.eval_config, {.threads = 1});
  const auto in_memory = evaluate_config(in.data(), config);
  for (std::size_t k = 0; k < eval::kNumMetrics; ++k) {
    const double x = from_file.aggregated[k], y = in_memory.result.aggregated[k];
    if (std::isnan(x)) {
      EXPECT_TRUE(std::isnan(y)) << eval::kMetricNames[k];
    } else {
      EXPECT_EQ(x, y) << eval::kMetricNames[k];
    }
  }
}

TEST(PerClass, TrackingEveryClassOnItsOwnWithOneConfigEqualsTheFullRun) {
  const auto config = small_grid().config(0);
  const auto& in = inputs();
  const auto full = evaluate_config(in.data(), config).result;
  tracking::TrackerConfig separate_config = config;
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    const auto cls = static_cast<ObjectClass>(c);
    separate_config.per_class.push_back({cls, tracking::class_only(config, cls)});
  }
  ASSERT_EQ(tracking::split_by_class(separate_config).size(), kNumTrackingClasses);  // no shared tracker
  const auto separate = evaluate_config(in.data(), separate_config).result;
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    for (const auto m : {eval::Metric::amota, eval::Metric::mota, eval::Metric::ids}) {
      const double x = full.label_metrics[eval::metric_index(m)][c];
      const double y = separate.label_metrics[eval::metric_index(m)][c];
      if (std::isnan(x)) {
        EXPECT_TRUE(std::isnan(y));
      } else {
        EXPECT_EQ(x, y) << kClassNames[c] << " " << eval::metric_name(m);
      }
    }
  }
}

TEST(PerClass, EachClassTakesItsBestRowAndTheCombinationIsEvaluated) {
  const auto grid = small_grid();
  const auto data = inputs().data();
  SweepRunOptions opt;
  opt.jobs = 2;
  const auto rows = merge_rows(run_configurations(data, grid, all_indices(grid), opt).rows);
  const auto best = rank_rows(rows, eval::Metric::amota).front();
  const auto outcome = evaluate_per_class(data, rows, best, eval::Metric::amota, grid.base(), 1);
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    const double chosen = rows[outcome.class_rows[c]].class_amota[c];
    for (const auto& r : rows) {
      if (!std::isnan(r.class_amota[c])) {
        EXPECT_LE(r.class_amota[c], chosen) << kClassNames[c];
      }
    }
    // Per-class tracking reproduces each chosen row's class AMOTA (class gating, no box limit hit).
    const double combined = outcome.per_class_tracking.label_metrics[0][c];
    if (std::isnan(chosen)) {
      EXPECT_TRUE(std::isnan(combined));
    } else {
      EXPECT_EQ(combined, chosen) << kClassNames[c];
    }
  }
  // The single config shares the best row's decay and update; its car gate is the best car gate.
  const auto best_config = row_config(rows[best], grid.base());
  EXPECT_EQ(outcome.single_config.decay, best_config.decay);
  EXPECT_EQ(outcome.single_config.score_update, best_config.score_update);
  EXPECT_GE(outcome.single_config_result.overall(eval::Metric::amota) + 1e-12,
            rows[best].metric(eval::Metric::amota));
  // And it was evaluated, not assumed: a fresh run of it gives the same numbers.
  const auto again = evaluate_config(data, outcome.single_config).result;
  EXPECT_EQ(again.overall(eval::Metric::amota), outcome.single_config_result.overall(eval::Metric::amota));
}

const char* kGridFlags = "--config cbmot-score --grid decay=0.1:0.3:0.1 --grid score_update=mul,max";

TEST(SweepCommand, WritesResultsAndABestConfigThatReproducesTheBestRow) {
  const auto out = fresh_dir("cli_best");
  const auto r = run_cli("sweep " + data_flags() + " " + kGridFlags + " --jobs 2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("rank"), std::string::npos) << r.output;
  const auto rows = read_results(out);
  ASSERT_EQ(rows.size(), 6u);
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(rows[i].index, i);
  const auto csv = read_bytes(out / kResultsCsv);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7);
  EXPECT_TRUE(csv.starts_with("index,decay,score_update,amota,amotp,")) << csv.substr(0, 80);
  EXPECT_NE(csv.find("amota.car"), std::string::npos);

  const auto best = rows[rank_rows(rows, eval::Metric::amota).front()];
  const auto config = tracking::load_config_file((out / kBestConfig).string());
  const auto ev = evaluate_config(inputs().data(), config);
  const auto again = make_row(best.index, best.params, tracking::to_json(config), ev.result);
  EXPECT_EQ(to_jsonl_line(again), to_jsonl_line(best));
}

TEST(SweepCommand, FilesAreIdenticalForOneAndTwoJobs) {
  const auto a = fresh_dir("cli_jobs1"), b = fresh_dir("cli_jobs2");
  ASSERT_EQ(run_cli("sweep " + data_flags() + " " + kGridFlags + " --jobs 1 --out " + a.string()).exit_code,
            0);
  ASSERT_EQ(run_cli("sweep " + data_flags() + " " + kGridFlags + " --jobs 2 --out " + b.string()).exit_code,
            0);
  for (const char* f : {kResultsJsonl, kResultsCsv, kBestConfig})
    EXPECT_EQ(read_bytes(a / f), read_bytes(b / f)) << f;
}

TEST(SweepCommand, ResumeSkipsConfigurationsAlreadyInTheResults) {
  const auto out = fresh_dir("cli_resume");
  ASSERT_EQ(
      run_cli("sweep " + data_flags() + " --config cbmot-score --grid decay=0.1,0.2 --out " + out.string())
          .exit_code,
      0);
  // Mark a finished row: if it were re-run, the mark would be overwritten.
  auto text = read_bytes(out / kResultsJsonl);
  const auto first_end = text.find('\n');
  auto row = nlohmann::json::parse(text.substr(0, first_end));
  row["metrics"]["amotp"] = 123.0;
  text = row.dump() + text.substr(first_end);
  io::write_file_atomically(out / kResultsJsonl, text);

  const auto r = run_cli("sweep " + data_flags() + " --config cbmot-score --grid decay=0.1,0.2,0.3 --out " +
                         out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2 already done, 1 to run"), std::string::npos) << r.output;
  const auto rows = read_results(out);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].metric(eval::Metric::amotp), 123.0);
  EXPECT_EQ(rows[2].params[0].second, "0.3");
}

TEST(SweepCommand, ShardsMergeIntoTheFullSweep) {
  const auto full = fresh_dir("cli_full"), s0 = fresh_dir("cli_s0"), s1 = fresh_dir("cli_s1"),
             merged = fresh_dir("cli_merged");
  ASSERT_EQ(run_cli("sweep " + data_flags() + " " + kGridFlags + " --out " + full.string()).exit_code, 0);
  ASSERT_EQ(
      run_cli("sweep " + data_flags() + " " + kGridFlags + " --shard 0/2 --out " + s0.string()).exit_code, 0);
  ASSERT_EQ(
      run_cli("sweep " + data_flags() + " " + kGridFlags + " --shard 1/2 --out " + s1.string()).exit_code, 0);
  EXPECT_EQ(read_results(s0).size(), 3u);
  EXPECT_EQ(read_results(s1).size(), 3u);
  const auto r = run_cli("sweep merge " + s0.string() + " " + s1.string() + " --out " + merged.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {kResultsJsonl, kResultsCsv, kBestConfig, kInputsFile}) {
    EXPECT_EQ(read_bytes(full / f), read_bytes(merged / f)) << f;
  }
}

TEST(SweepCommand, PerClassWritesTheEvaluatedCombination) {
  const auto out = fresh_dir("cli_per_class");
  const auto r = run_cli("sweep " + data_flags() +
                         " --config cbmot-score --grid decay=0.1,0.3 --grid max_distance.car=2,4 "
                         "--grid max_distance.pedestrian=0.5,1.5 --per-class --out " +
                         out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto report = nlohmann::json::parse(read_bytes(out / "best_per_class.json"));
  EXPECT_TRUE(report["per_class_tracking"]["metrics"]["amota"].is_number());
  EXPECT_TRUE(report["single_config"]["metrics"]["amota"].is_number());
  // best.json is the per-class combination, usable with `track --config`, and its reported metrics are
  // what tracking with it gives.
  const auto config = tracking::load_config_file((out / kBestConfig).string());
  EXPECT_EQ(config.per_class.size(), kNumTrackingClasses);
  EXPECT_EQ(tracking::to_json(config), report["per_class_tracking"]["config"]);
  const auto ev = evaluate_config(inputs().data(), config).result;
  EXPECT_EQ(ev.overall(eval::Metric::amota), report["per_class_tracking"]["metrics"]["amota"].get<double>());
  const auto tracks = out / "tracks.json";
  const auto t = run_cli("track --detections " + (simulated_data() / "detections.json").string() +
                         " --dataroot " + simulated_data().string() + " --split val --config " +
                         (out / kBestConfig).string() + " --output " + tracks.string());
  ASSERT_EQ(t.exit_code, 0) << t.output;
  const auto e = run_cli("eval --results " + tracks.string() + " --dataroot " + simulated_data().string() +
                         " --version v1.0-trainval --split val --output-dir " + (out / "eval").string());
  ASSERT_EQ(e.exit_code, 0) << e.output;
  auto text = read_bytes(out / "eval" / "metrics_summary.json");  // the devkit's format writes bare NaN
  for (std::size_t at; (at = text.find("NaN")) != std::string::npos;) text.replace(at, 3, "null");
  const auto summary = nlohmann::json::parse(text);
  EXPECT_NEAR(summary["amota"].get<double>(), report["per_class_tracking"]["metrics"]["amota"].get<double>(),
              1e-12);
}

TEST(SweepCommand, BadGridsFailBeforeAnyDataIsRead) {
  const std::string missing =
      "--detections /nonexistent/d.json --dataroot /nonexistent --config cbmot-score --out "
      "/tmp/unused_sweep_out";
  auto r = run_cli("sweep " + missing + " --grid decya=0,1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("decya"), std::string::npos) << r.output;
  r = run_cli("sweep " + missing + " --grid decay=0:0.1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("START:STOP:STEP"), std::string::npos) << r.output;
  r = run_cli("sweep " + missing + " --grid decay=0.5:0.1:0.1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("empty range"), std::string::npos) << r.output;
  r = run_cli("sweep " + missing + " --grid decay=0:1:0.01 --grid max_age=1:200:1 --max-configs 10000");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("more than --max-configs"), std::string::npos) << r.output;
  r = run_cli("sweep " + missing + " --grid decay=0,1 --metric amotaa");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("unknown metric"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists("/tmp/unused_sweep_out"));
}

TEST(SweepCommand, DetectionsOutsideTheSplitAreRefusedUnlessIgnored) {
  const auto dir = fresh_dir("cli_extra");
  auto det = nlohmann::json::parse(read_bytes(simulated_data() / "detections.json"));
  det["results"]["not-a-val-sample"] = nlohmann::json::array();
  io::write_file_atomically(dir / "det.json", det.dump());
  const std::string flags = "--detections " + (dir / "det.json").string() + " --dataroot " +
                            simulated_data().string() +
                            " --split val --config cbmot-score --grid decay=0.1 --out ";
  auto r = run_cli("sweep " + flags + (dir / "a").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("1 samples are not in split val"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "a" / kResultsJsonl));
  r = run_cli("sweep " + flags + (dir / "b").string() + " --ignore-extra-samples");
  EXPECT_EQ(r.exit_code, 0) << r.output;

  // No detection at all for the split's samples: refused before any configuration runs.
  nlohmann::json none;
  none["meta"] = det["meta"];
  none["results"]["not-a-val-sample"] = det["results"].begin().value();
  io::write_file_atomically(dir / "none.json", none.dump());
  r = run_cli("sweep --detections " + (dir / "none.json").string() + " --dataroot " +
              simulated_data().string() +
              " --split val --config cbmot-score --grid decay=0.1 --ignore-extra-samples --out " +
              (dir / "c").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("no detections for any sample of split val"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "c" / kResultsCsv));
}

TEST(SweepCommand, AnOutputPathThatIsAFileIsRefusedBeforeAnyWork) {
  const auto dir = fresh_dir("cli_outfile");
  io::write_file_atomically(dir / "file", "x");
  const auto r = run_cli("sweep " + data_flags() + " --config cbmot-score --grid decay=0.1 --out " +
                         (dir / "file").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("exists and is not a directory"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("loaded"), std::string::npos) << r.output;
}

TEST(SweepCommand, KalmanAndFusionKeysAreSweepable) {
  // A Kalman key: each row's effective config carries its value.
  const auto k = fresh_dir("cli_kalman");
  auto r = run_cli("sweep " + data_flags() + " --config " + std::string(SCORETRACK_SOURCE_DIR) +
                   "/configs/scoretrack.json --grid kalman.gate.car=1,2.5 --out " + k.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto rows = read_results(k);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].config["kalman"]["gate"]["car"], 1.0) << rows[0].config.dump();
  EXPECT_EQ(rows[1].config["kalman"]["gate"]["car"], 2.5) << rows[1].config.dump();

  // A fusion key, with the camera tracklets loaded once for both rows.
  const std::string samples = std::string(SCORETRACK_SOURCE_DIR) + "/data_samples";
  const auto f = fresh_dir("cli_fusion");
  r = run_cli("sweep --detections " + samples + "/detections.json --fuse " + samples +
              "/camera_tracks.json --dataroot " + samples +
              " --split val --config cbmot-fusion --grid fusion.decay2=0.1,0.6 --out " + f.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  rows = read_results(f);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].config["fusion"]["decay2"], 0.1) << rows[0].config.dump();
  EXPECT_EQ(rows[1].config["fusion"]["decay2"], 0.6);
  EXPECT_NE(rows[0].metric(eval::Metric::amota), rows[1].metric(eval::Metric::amota));  // the key is used
}

TEST(SweepCommand, TheKalmanTrackerWithAFusionStageScoresAsTrackFuseThenEval) {
  const std::string samples = std::string(SCORETRACK_SOURCE_DIR) + "/data_samples";
  const std::string db = " --dataroot " + samples + " --split val";
  const auto dir = fresh_dir("cli_kalman_fusion");
  auto r =
      run_cli("sweep --detections " + samples + "/detections.json --fuse " + samples + "/camera_tracks.json" +
              db + " --config scoretrack-fusion --grid fusion.decay2=0.4 --out " + (dir / "sweep").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = read_results(dir / "sweep");
  ASSERT_EQ(rows.size(), 1u);
  const auto tracks = (dir / "tracks.json").string();
  r = run_cli("track --detections " + samples + "/detections.json --fuse " + samples + "/camera_tracks.json" +
              db + " --config scoretrack-fusion --output " + tracks);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_cli("eval --results " + tracks + db + " --output-dir " + (dir / "eval").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir / "eval" / "metrics_summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(rows[0].metric(eval::Metric::amota), summary["amota"].get<double>());
  EXPECT_EQ(rows[0].metric(eval::Metric::ids), summary["ids"].get<double>());
}

TEST(SweepCommand, FuseWithAConfigWithoutAFusionStageFusesAsTrackDoes) {
  const std::string samples = std::string(SCORETRACK_SOURCE_DIR) + "/data_samples";
  const std::string flags = "sweep --detections " + samples + "/detections.json --dataroot " + samples +
                            " --split val --config cbmot-score --grid decay=0.1 --out ";
  const auto plain = fresh_dir("cli_fuse_plain"), fused = fresh_dir("cli_fuse_default");
  auto r = run_cli(flags + plain.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_cli(flags + fused.string() + " --fuse " + samples + "/camera_tracks.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto p = read_results(plain), f = read_results(fused);
  ASSERT_EQ(p.size(), 1u);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_FALSE(p[0].config.contains("fusion")) << p[0].config.dump();
  ASSERT_TRUE(f[0].config.contains("fusion")) << f[0].config.dump();
  EXPECT_NE(p[0].metric(eval::Metric::amota), f[0].metric(eval::Metric::amota));  // the camera is used

  // The same tracklets through `track --fuse` and `eval` give the sweep's row.
  const auto out = fused / "track.json";
  r = run_cli("track --detections " + samples + "/detections.json --frames " + samples +
              "/frames_meta.json --config cbmot-score --decay 0.1 --fuse " + samples +
              "/camera_tracks.json --output " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_cli("eval --results " + out.string() + " --dataroot " + samples +
              " --version v1.0-trainval --split val --no-cache --output-dir " + (fused / "eval").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto summary = nlohmann::json::parse(read_bytes(fused / "eval" / "metrics_summary.json"));
  EXPECT_NEAR(summary["amota"].get<double>(), f[0].metric(eval::Metric::amota), 1e-12);
}

TEST(SweepCommand, FusionWithoutCameraTrackletsOrWithPerClassIsRefusedBeforeLoading) {
  const std::string samples = std::string(SCORETRACK_SOURCE_DIR) + "/data_samples";
  const std::string base =
      "sweep --detections " + samples + "/detections.json --dataroot " + samples + " --split val ";
  const auto dir = fresh_dir("cli_fusion_refused");
  const std::pair<std::string, std::string> cases[] = {
      {"--grid fusion.decay2=0.1,0.6", "--fuse CAMERA.json"},
      {"--config cbmot-fusion --grid decay=0.1", "--fuse CAMERA.json"},
      {"--config cbmot-fusion --grid decay=0.1 --fuse " + samples + "/camera_tracks.json --per-class",
       "--per-class"},
      {"--config cbmot-score --grid decay=0.1 --fuse " + samples + "/camera_tracks.json --per-class",
       "--per-class"},
  };
  int i = 0;
  for (const auto& [flags, message] : cases) {
    const auto out = dir / std::to_string(i++);
    const auto r = run_cli(base + flags + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << flags << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("loaded"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out / kResultsJsonl)) << flags;
  }
  // As `track --set preset=`: a preset axis would discard --config and the other axes.
  const auto p = run_cli(base + "--config cbmot-score --grid preset=cbmot-fusion,centerpoint --out " +
                         (dir / "p").string());
  EXPECT_EQ(p.exit_code, 2) << p.output;
  EXPECT_NE(p.output.find("--config NAME"), std::string::npos) << p.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "p"));
  const auto r = run_cli(base + "--config cbmot-score --grid decay=0.1 --fuse " +
                         (dir / "missing.json").string() + " --out " + (dir / "m").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("missing.json"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("loaded"), std::string::npos) << r.output;
}

TEST(SweepCommand, AFolderInUseByAnotherSweepIsRefused) {
  const auto dir = fresh_dir("cli_locked");
  const auto out = dir / "out";
  {
    const io::DirectoryLock held(out, "--out");  // another sweep, as far as the command can tell
    const auto r =
        run_cli("sweep " + data_flags() + " --config cbmot-score --grid decay=0.1,0.2 --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("in use by another run"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(out.string()), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("loaded"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out / kResultsJsonl));
  }
  // Released (as when its holder exits, even killed): the folder is free, and no lock file stays behind.
  const auto r =
      run_cli("sweep " + data_flags() + " --config cbmot-score --grid decay=0.1,0.2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_results(out).size(), 2u);
  EXPECT_FALSE(std::filesystem::exists(out / io::DirectoryLock::kFileName));
}

// Two sweeps started at once on one folder: one runs, the other is refused or (if the first was done
// before it started) finds every row done. Either way the files are one sweep's rows, each once.
TEST(SweepCommand, TwoSweepsStartedAtOnceOnOneFolderNeverInterleave) {
  const auto dir = fresh_dir("cli_two_at_once");
  const auto out = dir / "out";
  const std::string cmd = std::string(SCORETRACK_BINARY) + " -q sweep " + data_flags() +
                          " --config cbmot-score --grid decay=0.05,0.1,0.15,0.2 --jobs 1 --out " +
                          out.string();
  scoretrack::testing::run_shell("(" + cmd + " > " + (dir / "1.log").string() + " 2>&1; echo $? > " +
                                 (dir / "1.rc").string() + ") & (" + cmd + " > " + (dir / "2.log").string() +
                                 " 2>&1; echo $? > " + (dir / "2.rc").string() + ") & wait");
  const int rc1 = std::stoi(read_bytes(dir / "1.rc")), rc2 = std::stoi(read_bytes(dir / "2.rc"));
  EXPECT_TRUE(rc1 == 0 || rc2 == 0) << read_bytes(dir / "1.log") << read_bytes(dir / "2.log");
  for (const auto& [rc, log] : {std::pair{rc1, dir / "1.log"}, std::pair{rc2, dir / "2.log"}}) {
    if (rc != 0) {
      EXPECT_EQ(rc, 2);
      EXPECT_NE(read_bytes(log).find("in use by another run"), std::string::npos) << read_bytes(log);
    }
  }
  const auto rows = read_results(out);
  ASSERT_EQ(rows.size(), 4u);
  std::set<std::uint64_t> indices;
  for (const auto& row : rows) indices.insert(row.index);
  EXPECT_EQ(indices.size(), 4u);
  const std::string csv = read_bytes(out / kResultsCsv);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);  // the header and one line per row
}

// `sweep merge` reads shards that a sweep may still be writing: a folder in use is refused, and no sweep
// starts on a folder while a merge reads it.
TEST(SweepMerge, AShardASweepIsStillWritingIsRefusedAndNothingIsWritten) {
  const auto dir = fresh_dir("merge_locked");
  const auto shard = dir / "shard", merged = dir / "merged";
  ASSERT_EQ(
      run_cli("sweep " + data_flags() + " --config cbmot-score --grid decay=0.1 --out " + shard.string())
          .exit_code,
      0);
  {
    const io::DirectoryLock running(shard, "--out");  // a sweep still writing the shard
    const auto r = run_cli("sweep merge " + shard.string() + " --out " + merged.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("in use by another run"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(shard.string()), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_FALSE(std::filesystem::exists(merged)) << "the merge left its --out behind";
  }
  const auto r = run_cli("sweep merge " + shard.string() + " --out " + merged.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_bytes(merged / kResultsJsonl), read_bytes(shard / kResultsJsonl));
  EXPECT_FALSE(std::filesystem::exists(shard / io::DirectoryLock::kFileName));
  EXPECT_FALSE(std::filesystem::exists(merged / io::DirectoryLock::kFileName));
}

TEST(SweepMerge, NoSweepStartsOnAShardWhileAMergeReadsIt) {
  const auto dir = fresh_dir("merge_reading");
  const auto shard = dir / "shard";
  ASSERT_EQ(
      run_cli("sweep " + data_flags() + " --config cbmot-score --grid decay=0.1 --out " + shard.string())
          .exit_code,
      0);
  const auto before = read_bytes(shard / kResultsJsonl);
  const io::DirectoryReadLock reading(shard, "sweep merge");  // a merge reading the shard
  const auto r =
      run_cli("sweep " + data_flags() + " --config cbmot-score --grid decay=0.1,0.2 --out " + shard.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("in use by another run"), std::string::npos) << r.output;
  EXPECT_EQ(read_bytes(shard / kResultsJsonl), before);
}

TEST(SweepMerge, AnOutputFolderThatIsAlsoAnInputIsMergedIntoInPlace) {
  const auto dir = fresh_dir("merge_in_place");
  const auto a = dir / "a", b = dir / "b";
  ASSERT_EQ(run_cli("sweep " + data_flags() +
                    " --config cbmot-score --grid decay=0.1,0.2 --shard 0/2 --out " + a.string())
                .exit_code,
            0);
  ASSERT_EQ(run_cli("sweep " + data_flags() +
                    " --config cbmot-score --grid decay=0.1,0.2 --shard 1/2 --out " + b.string())
                .exit_code,
            0);
  const auto r = run_cli("sweep merge " + a.string() + " " + b.string() + " --out " + a.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_results(a).size(), 2u);
}

TEST(SweepMerge, OptionsOfSweepItselfAreRefusedNotIgnored) {
  const auto dir = fresh_dir("merge_options");
  for (const std::string args :
       {"sweep --jobs 2 merge " + dir.string() + " --out " + (dir / "m").string(),
        "sweep merge " + dir.string() + " --out " + (dir / "m").string() + " --checkpoint-every 5"}) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("was given to sweep, not to merge"), std::string::npos) << args << "\n"
                                                                                    << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "m")) << args;
  }
}

namespace fingerprint {

// The simulated detections with every score halved: same samples and configs, other metrics.
std::filesystem::path halved_detections(const std::filesystem::path& dir) {
  auto det = nlohmann::json::parse(read_bytes(simulated_data() / "detections.json"));
  for (auto& [sample, boxes] : det["results"].items())
    for (auto& b : boxes) b["detection_score"] = b["detection_score"].get<double>() * 0.5;
  io::write_file_atomically(dir / "half.json", det.dump());
  return dir / "half.json";
}

std::string flags_with(const std::filesystem::path& detections) {
  return "--detections " + detections.string() + " --dataroot " + simulated_data().string() +
         " --split val --config cbmot-score --grid decay=0.1,0.2 --jobs 1";
}

}  // namespace fingerprint

TEST(SweepInputs, AResumeWithOtherDetectionsIsRefusedNamingWhatDiffers) {
  const auto dir = fresh_dir("fp_detections");
  const auto out = dir / "sw";
  ASSERT_EQ(run_cli("sweep " + fingerprint::flags_with(simulated_data() / "detections.json") + " --out " +
                    out.string())
                .exit_code,
            0);
  ASSERT_TRUE(std::filesystem::exists(out / kInputsFile));
  const auto before = read_bytes(out / kResultsJsonl);
  const auto r = run_cli("sweep " + fingerprint::flags_with(fingerprint::halved_detections(dir)) + " --out " +
                         out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("holds rows of other inputs"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("detections.hash"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("already done"), std::string::npos) << r.output;
  EXPECT_EQ(read_bytes(out / kResultsJsonl), before);
}

TEST(SweepInputs, AResumeWithAnotherEvalConfigIsRefused) {
  const auto dir = fresh_dir("fp_eval");
  const auto out = dir / "sw";
  const auto flags = fingerprint::flags_with(simulated_data() / "detections.json");
  ASSERT_EQ(run_cli("sweep " + flags + " --out " + out.string()).exit_code, 0);
  auto cfg = eval::default_eval_config().source;
  cfg["dist_th_tp"] = 0.5;
  io::write_file_atomically(dir / "ev.json", cfg.dump());
  auto r =
      run_cli("sweep " + flags + " --eval-config " + (dir / "ev.json").string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("eval_config differ"), std::string::npos) << r.output;
  // The same config as a file of its own (another name, another layout) is the same input.
  io::write_file_atomically(dir / "same.json", eval::default_eval_config().source.dump(4));
  r = run_cli("sweep " + flags + " --eval-config " + (dir / "same.json").string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2 already done, 0 to run"), std::string::npos) << r.output;
}

TEST(SweepInputs, AFingerprintWithAKeyGivenTwiceIsRefusedNamingTheFile) {
  const auto dir = fresh_dir("fp_duplicate");
  const auto out = dir / "sw";
  const auto flags = fingerprint::flags_with(simulated_data() / "detections.json");
  ASSERT_EQ(run_cli("sweep " + flags + " --out " + out.string()).exit_code, 0);
  std::string text = read_bytes(out / kInputsFile);
  text.insert(text.find('{') + 1, "\"split\": \"train\", ");
  io::write_file_atomically(out / kInputsFile, text);
  const auto before = read_bytes(out / kResultsJsonl);
  const auto r = run_cli("sweep " + flags + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find((out / kInputsFile).string() + ": key 'split' is given twice"), std::string::npos)
      << r.output;
  EXPECT_EQ(read_bytes(out / kResultsJsonl), before);
}

TEST(SweepInputs, AFolderWhereTheFingerprintShouldBeIsNamedAsOne) {
  const auto out = fresh_dir("fp_folder") / "sw";
  std::filesystem::create_directories(out / kInputsFile);
  const auto r = run_cli("sweep " + fingerprint::flags_with(simulated_data() / "detections.json") +
                         " --out " + out.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find((out / kInputsFile).string() + ": is a folder, not a file"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(out / kResultsJsonl));
}

TEST(SweepInputs, AFolderWithRowsButNoFingerprintIsRefusedSayingHowToProceed) {
  const auto dir = fresh_dir("fp_old");
  const auto out = dir / "sw";
  const auto flags = fingerprint::flags_with(simulated_data() / "detections.json");
  ASSERT_EQ(run_cli("sweep " + flags + " --out " + out.string()).exit_code, 0);
  std::filesystem::remove(out / kInputsFile);  // as an older scoretrack left it
  const auto r = run_cli("sweep " + flags + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("has rows but no inputs.json"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("use a new --out"), std::string::npos) << r.output;
}

TEST(SweepInputs, MergingFoldersOfOtherDetectionsIsRefusedNotDeduplicated) {
  const auto dir = fresh_dir("fp_merge");
  const auto a = dir / "a", b = dir / "b", m = dir / "m";
  ASSERT_EQ(run_cli("sweep " + fingerprint::flags_with(simulated_data() / "detections.json") + " --out " +
                    a.string())
                .exit_code,
            0);
  ASSERT_EQ(run_cli("sweep " + fingerprint::flags_with(fingerprint::halved_detections(dir)) + " --out " +
                    b.string())
                .exit_code,
            0);
  auto r = run_cli("sweep merge " + a.string() + " " + b.string() + " --out " + m.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(b.string() + " holds rows of other inputs than " + a.string()), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("duplicates"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(m));
  std::filesystem::remove(b / kInputsFile);
  r = run_cli("sweep merge " + a.string() + " " + b.string() + " --out " + m.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(b.string() + ": no inputs.json"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(m));
}

TEST(SweepInputs, FingerprintDifferencesNameTheEntriesOfAFile) {
  const nlohmann::ordered_json a = {{"detections", {{"path", "/d.json"}, {"size", 1}, {"hash", "x"}}},
                                    {"split", "val"}};
  auto b = a;
  b["detections"]["size"] = 2;
  b["split"] = "mini_val";
  EXPECT_EQ(fingerprint_differences(a, a), "");
  EXPECT_EQ(fingerprint_differences(a, b), "detections.size, split");
}

}  // namespace
}  // namespace scoretrack::sweep
