// Sweeps ranked by eval --extra-metrics' HOTA and IDF1: the rows' values against a direct eval of a
// configuration's tracks, resume and merge with the extra columns, per-class selection by HOTA, and
// sweeps that do not ask for them writing what they always did.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "scoretrack/core/error.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/sweep/per_class_selection.hpp"
#include "scoretrack/sweep/rank_metric.hpp"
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

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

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

SweepData extra_data() {
  SweepData data = inputs().data();
  data.extra_metrics = true;
  return data;
}

RankMetric metric(std::string_view name) {
  const auto m = RankMetric::parse(name);
  if (!m) throw std::runtime_error("unknown metric " + std::string(name));
  return *m;
}

// A JSON file of the devkit's format (bare NaN) parsed.
nlohmann::json read_devkit_json(const std::filesystem::path& p) {
  auto text = read_bytes(p);
  for (std::size_t at; (at = text.find("NaN")) != std::string::npos;) text.replace(at, 3, "null");
  return nlohmann::json::parse(text);
}

SweepRow row_with_hota(std::uint64_t index, double hota, double idfn) {
  SweepRow r;
  r.index = index;
  r.params = {{"decay", std::to_string(index)}};
  tracking::TrackerConfig c = *tracking::preset("cbmot-score");  // decay acts in the score lifecycle
  c.decay = 0.01 * static_cast<double>(index);
  r.config = tracking::to_json(c);
  r.metrics.fill(0.5);
  r.class_amota.fill(0.5);
  r.class_mota.fill(0.5);
  ExtraRowMetrics e;
  e.means.fill(0.25);
  e.means[kExtraHota] = hota;
  e.means[13] = idfn;  // idfn
  e.class_hota.fill(hota);
  e.class_idf1.fill(kNaN);
  r.extra = e;
  return r;
}

const char* kGrid = "--config cbmot-score --grid decay=0.05,0.3 --grid max_distance.car=1,4";

TEST(RankMetric, ExtraNamesAreRankingMetricsWithTheirDirection) {
  EXPECT_TRUE(metric("hota").is_extra());
  EXPECT_TRUE(metric("idf1").is_extra());
  EXPECT_FALSE(metric("amota").is_extra());
  EXPECT_TRUE(metric("hota").higher_is_better());
  EXPECT_TRUE(metric("idtp").higher_is_better());
  EXPECT_FALSE(metric("idfn").higher_is_better());
  EXPECT_FALSE(metric("ids").higher_is_better());
  EXPECT_TRUE(metric("hota").has_class_values());
  EXPECT_FALSE(metric("deta").has_class_values());
  EXPECT_EQ(metric("assa").name(), "assa");
  EXPECT_FALSE(RankMetric::parse("hotaa"));
  EXPECT_NE(rank_metric_names().find("hota"), std::string::npos);
}

TEST(RankMetric, RowsAreRankedByHotaAndRowsWithoutItComeLast) {
  std::vector<SweepRow> rows = {row_with_hota(0, 0.4, 9), row_with_hota(1, 0.7, 12),
                                row_with_hota(2, 0.5, 3)};
  rows.push_back(row_with_hota(3, 0.9, 1));
  rows.back().extra.reset();  // a row of a sweep without the extra metrics
  EXPECT_EQ(rank_rows(rows, metric("hota")), (std::vector<std::size_t>{1, 2, 0, 3}));
  EXPECT_EQ(rank_rows(rows, metric("idfn")), (std::vector<std::size_t>{2, 0, 1, 3}));  // fewer is better
  EXPECT_NE(ranked_table(rows, metric("hota"), 1).find("hota"), std::string::npos);
  EXPECT_TRUE(std::isnan(metric("hota").class_value(rows[3], ObjectClass::car)));
  EXPECT_EQ(metric("hota").class_value(rows[1], ObjectClass::car), 0.7);
  EXPECT_THROW(metric("deta").class_value(rows[1], ObjectClass::car), ConfigError);
}

TEST(ResultsFilesWithExtraMetrics, RowsRoundTripAndTheCsvGainsColumnsOnlyWhenARowHasThem) {
  const auto dir = fresh_dir("extra_roundtrip");
  std::vector<SweepRow> rows = {row_with_hota(0, 0.4, 9), row_with_hota(1, kNaN, 2)};
  write_results(dir, rows);
  const auto back = read_results(dir);
  ASSERT_EQ(back.size(), 2u);
  ASSERT_TRUE(back[0].extra && back[1].extra);
  EXPECT_EQ(to_jsonl_line(back[0]), to_jsonl_line(rows[0]));
  EXPECT_EQ(to_jsonl_line(back[1]), to_jsonl_line(rows[1]));
  EXPECT_TRUE(std::isnan(back[1].extra->means[kExtraHota]));
  const auto csv = read_bytes(dir / kResultsCsv);
  EXPECT_NE(csv.find(",mota.truck,hota,deta,"), std::string::npos) << csv.substr(0, 400);
  EXPECT_NE(csv.find(",idf1.truck\n"), std::string::npos);

  // A row without them: no "extra_metrics" key, no extra columns; in a mixed file its cells are "nan".
  SweepRow plain = rows[0];
  plain.extra.reset();
  EXPECT_EQ(to_jsonl_line(plain).find("extra_metrics"), std::string::npos);
  EXPECT_EQ(csv_header({"decay"}).find("hota"), std::string::npos);
  const auto line = csv_line(plain, {"decay"}, true);
  EXPECT_EQ(std::count(line.begin(), line.end(), ','),
            std::count(csv.begin(), csv.begin() + static_cast<std::ptrdiff_t>(csv.find('\n')), ','));
  EXPECT_NE(line.find(",nan,nan,nan"), std::string::npos) << line;
}

TEST(SweepPlanWithExtraMetrics, RowsWithoutThemRunAgainAndStayUntilReplaced) {
  const auto grid = make_grid(*tracking::preset("cbmot-score"), {parse_axis("decay=0.1,0.2,0.3")}, 100);
  std::vector<SweepRow> existing;
  for (std::uint64_t i = 0; i < 2; ++i) {
    SweepRow r = row_with_hota(i, 0.5, 1);
    r.config = tracking::to_json(grid.config(i));
    r.params = grid.parameters(i);
    existing.push_back(r);
  }
  existing[1].extra.reset();
  const auto plain = plan_sweep(grid, Shard{}, existing);
  EXPECT_EQ(plain.todo, (std::vector<std::uint64_t>{2}));
  EXPECT_EQ(plain.done.size(), 2u);
  EXPECT_TRUE(plain.stale.empty());
  const auto plan = plan_sweep(grid, Shard{}, existing, true);
  EXPECT_EQ(plan.todo, (std::vector<std::uint64_t>{1, 2}));
  ASSERT_EQ(plan.done.size(), 1u);
  EXPECT_EQ(plan.done[0].index, 0u);
  ASSERT_EQ(plan.stale.size(), 1u);  // written back by a checkpoint until row 1 is run again
  EXPECT_EQ(plan.stale[0].index, 1u);
  EXPECT_TRUE(plan.foreign.empty());
  // Once the new row exists, merging keeps it and drops the stale one.
  SweepRow fresh = existing[1];
  fresh.extra = row_with_hota(1, 0.75, 1).extra;
  const auto merged = merge_rows({fresh, plan.stale[0]});
  ASSERT_EQ(merged.size(), 1u);
  ASSERT_TRUE(merged[0].extra);
  EXPECT_EQ(merged[0].extra->means[kExtraHota], 0.75);
}

TEST(SweepWithExtraMetrics, RankingByHotaPicksTheRowWhoseDirectEvalHotaIsHighest) {
  const auto out = fresh_dir("hota_best");
  const auto r =
      run_cli("sweep " + data_flags() + " " + kGrid + " --metric hota --jobs 2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("best by hota"), std::string::npos) << r.output;
  const auto rows = read_results(out);
  ASSERT_EQ(rows.size(), 4u);
  std::set<double> values;
  for (const auto& row : rows) {
    ASSERT_TRUE(row.extra) << row.index;
    values.insert(row.extra->means[kExtraHota]);
  }
  EXPECT_GT(values.size(), 1u);  // the grid changes HOTA, so the ranking means something
  const auto& best = rows[rank_rows(rows, metric("hota")).front()];
  for (const auto& row : rows) EXPECT_LE(row.extra->means[kExtraHota], best.extra->means[kExtraHota]);

  // best.json is that row's config; tracking with it and `eval --extra-metrics` give the row's numbers.
  const auto tracks = out / "tracks.json";
  const auto t = run_cli("track --detections " + (simulated_data() / "detections.json").string() +
                         " --dataroot " + simulated_data().string() + " --split val --config " +
                         (out / kBestConfig).string() + " --output " + tracks.string());
  ASSERT_EQ(t.exit_code, 0) << t.output;
  const auto e =
      run_cli("eval --results " + tracks.string() + " --dataroot " + simulated_data().string() +
              " --version v1.0-trainval --split val --extra-metrics --output-dir " + (out / "eval").string());
  ASSERT_EQ(e.exit_code, 0) << e.output;
  const auto summary = read_devkit_json(out / "eval" / "metrics_summary.json");
  const auto& extra = summary.at("extra_metrics");
  EXPECT_EQ(extra.at("hota").get<double>(), best.extra->means[kExtraHota]);
  EXPECT_EQ(extra.at("idf1").get<double>(), best.extra->means[kExtraIdf1]);
  EXPECT_EQ(extra.at("assa").get<double>(), best.extra->means[2]);
  EXPECT_EQ(extra.at("idfn").get<double>(), best.extra->means[13]);
  EXPECT_EQ(summary.at("amota").get<double>(), best.metric(eval::Metric::amota));
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    const auto& h = extra.at("label_metrics").at("hota").at(std::string(kClassNames[c]));
    const auto& i = extra.at("label_metrics").at("idf1").at(std::string(kClassNames[c]));
    if (h.is_null()) {
      EXPECT_TRUE(std::isnan(best.extra->class_hota[c])) << kClassNames[c];
    } else {
      EXPECT_EQ(h.get<double>(), best.extra->class_hota[c]) << kClassNames[c];
      EXPECT_EQ(i.get<double>(), best.extra->class_idf1[c]) << kClassNames[c];
    }
  }
}

TEST(SweepWithExtraMetrics, WithoutThemTheFilesAreThoseOfAPlainSweep) {
  // --extra-metrics adds the key and the columns and changes nothing else.
  const auto plain = fresh_dir("extra_plain"), extra = fresh_dir("extra_flag");
  ASSERT_EQ(run_cli("sweep " + data_flags() + " " + kGrid + " --out " + plain.string()).exit_code, 0);
  const auto r = run_cli("sweep " + data_flags() + " " + kGrid + " --extra-metrics --out " + extra.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto plain_jsonl = read_bytes(plain / kResultsJsonl);
  EXPECT_EQ(plain_jsonl.find("extra_metrics"), std::string::npos);
  EXPECT_EQ(read_bytes(plain / kResultsCsv).find("hota"), std::string::npos);
  std::string stripped;
  for (auto& row : read_results(extra)) {
    ASSERT_TRUE(row.extra);
    row.extra.reset();
    stripped += to_jsonl_line(row);
  }
  EXPECT_EQ(stripped, plain_jsonl);
  EXPECT_EQ(read_bytes(extra / kBestConfig), read_bytes(plain / kBestConfig));  // still ranked by amota
}

TEST(SweepWithExtraMetrics, ResumeComputesMissingExtraMetricsAndKeepsThem) {
  const auto out = fresh_dir("extra_resume");
  ASSERT_EQ(
      run_cli("sweep " + data_flags() + " --config cbmot-score --grid decay=0.1,0.3 --out " + out.string())
          .exit_code,
      0);
  // Ranking by HOTA needs it in every row: the two old rows run again, one new row runs.
  auto r = run_cli("sweep " + data_flags() +
                   " --config cbmot-score --grid decay=0.1,0.3,0.5 --metric hota --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("0 already done, 3 to run"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2 of them have rows without extra metrics"), std::string::npos) << r.output;
  const auto with_extra = read_results(out);
  ASSERT_EQ(with_extra.size(), 3u);
  for (const auto& row : with_extra) EXPECT_TRUE(row.extra) << row.index;
  const auto jsonl = read_bytes(out / kResultsJsonl), csv = read_bytes(out / kResultsCsv);

  // A resumed run that does not ask for them keeps the rows (and their columns) as they are.
  r = run_cli("sweep " + data_flags() + " --config cbmot-score --grid decay=0.1,0.3,0.5 --out " +
              out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("3 already done, 0 to run"), std::string::npos) << r.output;
  EXPECT_EQ(read_bytes(out / kResultsJsonl), jsonl);
  EXPECT_EQ(read_bytes(out / kResultsCsv), csv);
  // And one that asks for them has nothing left to do.
  r = run_cli("sweep " + data_flags() +
              " --config cbmot-score --grid decay=0.1,0.3,0.5 --metric idf1 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("3 already done, 0 to run"), std::string::npos) << r.output;
  EXPECT_EQ(read_bytes(out / kResultsJsonl), jsonl);
}

TEST(SweepWithExtraMetrics, ShardsRankedByHotaMergeIntoTheFullSweep) {
  const auto full = fresh_dir("hota_full"), s0 = fresh_dir("hota_s0"), s1 = fresh_dir("hota_s1"),
             merged = fresh_dir("hota_merged");
  const std::string flags = "sweep " + data_flags() + " " + kGrid + " --metric hota";
  ASSERT_EQ(run_cli(flags + " --out " + full.string()).exit_code, 0);
  ASSERT_EQ(run_cli(flags + " --shard 0/2 --out " + s0.string()).exit_code, 0);
  ASSERT_EQ(run_cli(flags + " --shard 1/2 --out " + s1.string()).exit_code, 0);
  const auto r =
      run_cli("sweep merge " + s0.string() + " " + s1.string() + " --metric hota --out " + merged.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {kResultsJsonl, kResultsCsv, kBestConfig}) {
    EXPECT_EQ(read_bytes(full / f), read_bytes(merged / f)) << f;
  }
  EXPECT_NE(read_bytes(merged / kResultsCsv).find(",hota,"), std::string::npos);
}

TEST(PerClassByHota, EachClassTakesItsBestRowAndTheCombinationKeepsEachClassHota) {
  const auto grid = make_grid(*tracking::preset("cbmot-score"),
                              {parse_axis("decay=0.05,0.3"), parse_axis("max_distance.car=1,4")}, 100);
  std::vector<std::uint64_t> all;
  for (std::uint64_t i = 0; i < grid.size(); ++i) all.push_back(i);
  const auto data = extra_data();
  SweepRunOptions opt;
  opt.jobs = 2;
  const auto rows = merge_rows(run_configurations(data, grid, all, opt).rows);
  const auto hota = metric("hota");
  const auto best = rank_rows(rows, hota).front();
  const auto outcome = evaluate_per_class(data, rows, best, hota, grid.base(), 1);
  ASSERT_TRUE(outcome.per_class_extra && outcome.single_config_extra);
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    const double chosen = rows[outcome.class_rows[c]].extra->class_hota[c];
    for (const auto& r : rows) {
      if (!std::isnan(r.extra->class_hota[c])) {
        EXPECT_LE(r.extra->class_hota[c], chosen) << kClassNames[c];
      }
    }
    // Each class tracked on its own with its chosen row's parameters keeps that row's class HOTA.
    const auto& e = outcome.per_class_extra->classes[c];
    if (std::isnan(chosen)) {
      EXPECT_FALSE(e.evaluated) << kClassNames[c];
    } else {
      EXPECT_EQ(eval::extra_metric_value(e.hota, e.identity, kExtraHota), chosen) << kClassNames[c];
    }
  }
  EXPECT_GE(hota.value(outcome.per_class_tracking, &*outcome.per_class_extra) + 1e-12,
            hota.value(rows[best]));
  const auto report = per_class_report(rows, best, hota, outcome);
  EXPECT_EQ(report["metric"], "hota");
  EXPECT_TRUE(report["per_class_tracking"]["extra_metrics"]["hota"].is_number());
  EXPECT_TRUE(report["classes"]["car"]["hota"].is_number());
}

TEST(PerClassByHota, TheCommandSelectsByHotaAndRefusesMetricsWithoutClassValues) {
  const auto out = fresh_dir("hota_per_class");
  auto r =
      run_cli("sweep " + data_flags() + " " + kGrid + " --metric hota --per-class --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("per-class selection by hota"), std::string::npos) << r.output;
  const auto report = nlohmann::json::parse(read_bytes(out / "best_per_class.json"));
  EXPECT_EQ(report["metric"], "hota");
  EXPECT_TRUE(report["per_class_tracking"]["extra_metrics"]["hota"].is_number());
  EXPECT_TRUE(report["single_config"]["extra_metrics"]["idf1"].is_number());

  r = run_cli("sweep " + data_flags() + " " + kGrid + " --metric deta --per-class --out " +
              (out / "refused").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("amota, mota, hota or idf1"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out / "refused"));
}

TEST(SweepWithExtraMetrics, MergeRankingByHotaWarnsAboutRowsWithoutIt) {
  const auto plain = fresh_dir("hota_merge_plain"), merged = fresh_dir("hota_merge_out");
  ASSERT_EQ(
      run_cli("sweep " + data_flags() + " --config cbmot-score --grid decay=0.1 --out " + plain.string())
          .exit_code,
      0);
  const auto r = run_cli("sweep merge " + plain.string() + " --metric hota --out " + merged.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("1 of 1 rows have no hota"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace scoretrack::sweep
