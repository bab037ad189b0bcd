#include "scoretrack/sweep/results_files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "scoretrack/core/error.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/tracking/tracker_config.hpp"
#include "sweep_test_support.hpp"

namespace scoretrack::sweep {
namespace {

SweepRow row(std::uint64_t index, double decay, double amota) {
  SweepRow r;
  r.index = index;
  r.params = {{"decay", format_number(decay)}, {"score_update", "mul"}};
  tracking::TrackerConfig c = *tracking::preset("cbmot-score");  // decay acts in the score lifecycle
  c.decay = decay;
  r.config = tracking::to_json(c);
  r.metrics.fill(0.5);
  r.metrics[eval::metric_index(eval::Metric::amota)] = amota;
  r.class_amota.fill(0.25);
  r.class_mota.fill(std::numeric_limits<double>::quiet_NaN());
  return r;
}

TEST(ResultsFiles, RowsRoundTripThroughJsonlIncludingNaN) {
  const auto dir = testing::fresh_dir("roundtrip");
  const std::vector<SweepRow> rows = {row(1, 0.1, std::numeric_limits<double>::quiet_NaN()),
                                      row(0, 0.05, 0.61)};
  write_results(dir, rows);
  const auto back = read_results(dir);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].index, 0u);  // written in grid order
  EXPECT_EQ(to_jsonl_line(back[0]), to_jsonl_line(rows[1]));
  EXPECT_EQ(to_jsonl_line(back[1]), to_jsonl_line(rows[0]));
  EXPECT_TRUE(std::isnan(back[1].metric(eval::Metric::amota)));
  EXPECT_EQ(back[0].params[0].second, "0.05");
  const auto csv = testing::read_bytes(dir / kResultsCsv);
  EXPECT_NE(csv.find("\n1,0.1,mul,nan,"), std::string::npos) << csv;
}

TEST(ResultsFiles, ARowWithAKeyGivenTwiceIsRefusedNamingItsLine) {
  const auto dir = testing::fresh_dir("duplicate-key");
  write_results(dir, {row(0, 0.1, 0.5), row(1, 0.2, 0.6)});
  std::string text = testing::read_bytes(dir / kResultsJsonl);
  const auto second = text.find('\n') + 1;
  text.insert(second + 1, "\"index\": 7, ");  // {"index": 7, "index": 1, ...
  io::write_file_atomically(dir / kResultsJsonl, text);
  try {
    (void)read_results(dir);
    FAIL() << "read";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(kResultsJsonl), std::string::npos) << what;
    EXPECT_NE(what.find("line 2"), std::string::npos) << what;
    EXPECT_NE(what.find("'index' is given twice"), std::string::npos) << what;
  }
}

TEST(ResultsFiles, ReadingKeepsTheParameterOrderSoAMergeWritesTheSameColumns) {
  const auto dir = testing::fresh_dir("param-order");
  SweepRow r = row(0, 0.1, 0.5);
  r.params = {{"score_update", "max"}, {"decay", "0.1"}, {"activation_threshold", "0"}};
  write_results(dir, {r});
  const auto back = read_results(dir);
  ASSERT_EQ(back.size(), 1u);
  ASSERT_EQ(back[0].params.size(), 3u);
  EXPECT_EQ(back[0].params[0].first, "score_update");
  EXPECT_EQ(back[0].params[2].first, "activation_threshold");
  const auto again = testing::fresh_dir("param-order-again");
  write_results(again, back);
  EXPECT_EQ(testing::read_bytes(again / kResultsCsv), testing::read_bytes(dir / kResultsCsv));
}

TEST(ResultsFiles, MissingFileIsNoRowsAndBrokenLinesAreErrors) {
  const auto dir = testing::fresh_dir("broken");
  EXPECT_TRUE(read_results(dir).empty());
  io::write_file_atomically(dir / kResultsJsonl, to_jsonl_line(row(0, 0.1, 0.5)) + "{\"index\": 1\n");
  try {
    read_results(dir);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
}

TEST(ResultsFiles, MergeKeepsEachConfigOnceInGridOrder) {
  const auto merged = merge_rows({row(2, 0.2, 0.3), row(0, 0.0, 0.1), row(2, 0.2, 0.9), row(1, 0.1, 0.2)});
  ASSERT_EQ(merged.size(), 3u);
  EXPECT_EQ(merged[0].index, 0u);
  EXPECT_EQ(merged[2].index, 2u);
  EXPECT_EQ(merged[2].metric(eval::Metric::amota), 0.3);  // the first seen
}

TEST(Ranking, BestFirstNaNLastTiesByIndex) {
  const std::vector<SweepRow> rows = {row(0, 0.0, 0.4), row(1, 0.1, std::numeric_limits<double>::quiet_NaN()),
                                      row(2, 0.2, 0.6), row(3, 0.3, 0.4)};
  EXPECT_EQ(rank_rows(rows, eval::Metric::amota), (std::vector<std::size_t>{2, 0, 3, 1}));
  auto ids = rows;
  const double switches[] = {10, 7, 3, 5};
  for (std::size_t i = 0; i < ids.size(); ++i)
    ids[i].metrics[eval::metric_index(eval::Metric::ids)] = switches[i];
  EXPECT_EQ(rank_rows(ids, eval::Metric::ids).front(), 2u);  // fewer switches is better
  const auto table = ranked_table(rows, eval::Metric::amota, 2);
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 3);
  EXPECT_NE(table.find("0.6000"), std::string::npos) << table;
}

}  // namespace
}  // namespace scoretrack::sweep
