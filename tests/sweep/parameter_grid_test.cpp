#include "scoretrack/sweep/parameter_grid.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "../io/test_files.hpp"
#include "scoretrack/core/error.hpp"

namespace scoretrack::sweep {
namespace {

using Values = std::vector<std::string>;

// decay and score_update act in the score lifecycle only: grids over them start from a score config.
tracking::TrackerConfig score_base() {
  return *tracking::preset("cbmot-score");
}

TEST(GridParsing, RangeWithFloatingEndpointsIncludesTheStop) {
  const auto a = parse_axis("decay=0:0.4:0.05");
  EXPECT_EQ(a.name, "decay");
  EXPECT_EQ(a.values, (Values{"0", "0.05", "0.1", "0.15", "0.2", "0.25", "0.3", "0.35", "0.4"}));
  // 3 * 0.1 > 0.3 in binary; the stop must still be included.
  EXPECT_EQ(parse_axis("decay=0:0.3:0.1").values, (Values{"0", "0.1", "0.2", "0.3"}));
  EXPECT_EQ(parse_axis("max_distance.car=2:5:0.5").values, (Values{"2", "2.5", "3", "3.5", "4", "4.5", "5"}));
}

TEST(GridParsing, RangeStopsBeforeAStopThatIsNotOnTheStep) {
  EXPECT_EQ(parse_axis("decay=0.1:0.35:0.1").values, (Values{"0.1", "0.2", "0.3"}));
}

TEST(GridParsing, IntegerRangeGivesIntegers) {
  EXPECT_EQ(parse_axis("max_age=1:7:3").values, (Values{"1", "4", "7"}));
  EXPECT_EQ(parse_axis("max_age=3:3:1").values, (Values{"3"}));
}

TEST(GridParsing, ListKeepsItsOrderAndTrimsSpaces) {
  EXPECT_EQ(parse_axis("score_update=mul, parallel,add,max").values,
            (Values{"mul", "parallel", "add", "max"}));
}

TEST(GridParsing, ShortAliasesNameTheThresholdParameters) {
  EXPECT_EQ(parse_axis("activation=0,0.1").name, "activation_threshold");
  EXPECT_EQ(parse_axis("deletion=0").name, "deletion_threshold");
  EXPECT_EQ(parse_axis("detection=none,0.2").name, "detection_threshold");
}

TEST(GridParsing, MalformedSpecsAreConfigErrors) {
  for (const char* spec :
       {"decay", "=0,1", "decay=", "decay=0:1", "decay=0:1:0", "decay=0:1:-0.1", "decay=1:0:0.1",
        "decay=a:1:0.1", "decay=0:1:0.1:2", "decay=0,,1", "decay=0:1x:0.5"}) {
    EXPECT_THROW(parse_axis(spec), ConfigError) << spec;
  }
}

TEST(GridValidation, UnknownParameterAndBadValuesFailBeforeWork) {
  EXPECT_THROW(make_grid({}, {parse_axis("decya=0,1")}, 100), ConfigError);
  EXPECT_THROW(make_grid({}, {parse_axis("max_distance.cra=1,2")}, 100), ConfigError);
  EXPECT_THROW(make_grid(score_base(), {parse_axis("score_update=mul,mult")}, 100), ConfigError);
  EXPECT_THROW(make_grid({}, {parse_axis("max_age=1:2:0.5")}, 100), ConfigError);  // 1.5 is not an integer
  EXPECT_THROW(make_grid(score_base(), {parse_axis("decay=0:2:0.5")}, 100), ConfigError);  // decay > 1
  EXPECT_THROW(make_grid(score_base(), {parse_axis("decay=0,0.1"), parse_axis("decay=0.2")}, 100),
               ConfigError);
  EXPECT_THROW(make_grid(score_base(), {parse_axis("decay=0.1,0.1")}, 100), ConfigError);
  try {
    make_grid({}, {parse_axis("decya=0,1")}, 100);
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("decya"), std::string::npos) << e.what();
  }
}

std::string grid_refusal(const tracking::TrackerConfig& base, const std::vector<GridAxis>& axes) {
  try {
    make_grid(base, axes, 100);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// decay, score_update and score_model act in the score lifecycle only: a grid with any point that sets
// one of them with the count lifecycle is refused as a whole, naming the point's values of those keys.
TEST(GridValidation, AGridWithAnyPointThatTheCountLifecycleWouldIgnoreIsRefusedAsAWhole) {
  const auto count = *tracking::preset("centerpoint");
  EXPECT_EQ(
      grid_refusal(count, {parse_axis("decay=0,0.1")}),
      "grid: decay=0.1: invalid tracker config: decay 0.1 applies to the score lifecycle only (lifecycle is "
      "count)");
  EXPECT_EQ(grid_refusal(count, {parse_axis("max_age=2,3"), parse_axis("score_update=mul,max")}),
            "grid: score_update=max: invalid tracker config: score_update max applies to the score lifecycle "
            "only (lifecycle is count)");
  EXPECT_EQ(
      grid_refusal(count, {parse_axis("lifecycle=score,count"), parse_axis("decay=0,0.2")}),
      "grid: lifecycle=count decay=0.2: invalid tracker config: decay 0.2 applies to the score lifecycle "
      "only (lifecycle is count)");
  // The base's own decay, left behind by a lifecycle axis.
  EXPECT_EQ(grid_refusal(score_base(), {parse_axis("lifecycle=score,count")}),
            "grid: lifecycle=count: invalid tracker config: decay 0.2 applies to the score lifecycle only "
            "(lifecycle is count)");
  // Every point valid: in any order of the axes, and over a count base when the grid makes it score.
  EXPECT_EQ(
      grid_refusal(count, {parse_axis("decay=0"), parse_axis("score_update=mul"), parse_axis("max_age=2,3")}),
      "");
  EXPECT_EQ(grid_refusal(count, {parse_axis("decay=0,0.2"), parse_axis("lifecycle=score")}), "");
  EXPECT_EQ(grid_refusal(score_base(), {parse_axis("decay=0"), parse_axis("lifecycle=count,score")}), "");
  const auto grid = make_grid(count, {parse_axis("decay=0,0.2"), parse_axis("lifecycle=score")}, 100);
  EXPECT_EQ(grid.config(1).lifecycle, tracking::Lifecycle::score);
  EXPECT_DOUBLE_EQ(grid.config(1).decay, 0.2);
}

TEST(GridValidation, GridLargerThanMaxConfigsIsRejected) {
  const auto axes =
      std::vector{parse_axis("decay=0:0.4:0.05"), parse_axis("score_update=mul,parallel,add,max")};
  EXPECT_EQ(make_grid(score_base(), axes, 36).size(), 36u);
  EXPECT_THROW(make_grid(score_base(), axes, 35), ConfigError);
}

TEST(CartesianProduct, LastAxisVariesFastest) {
  const auto grid =
      make_grid(score_base(), {parse_axis("decay=0.1,0.2"), parse_axis("score_update=mul,max,add")}, 100);
  ASSERT_EQ(grid.size(), 6u);
  std::vector<std::string> seen;
  for (std::uint64_t i = 0; i < grid.size(); ++i) {
    const auto p = grid.parameters(i);
    seen.push_back(p[0].second + "/" + p[1].second);
  }
  EXPECT_EQ(seen, (Values{"0.1/mul", "0.1/max", "0.1/add", "0.2/mul", "0.2/max", "0.2/add"}));
  const auto c = grid.config(4);
  EXPECT_DOUBLE_EQ(c.decay, 0.2);
  EXPECT_EQ(c.score_update, tracking::ScoreUpdate::max);
}

TEST(CartesianProduct, EmptyGridIsTheBaseConfigAlone) {
  tracking::TrackerConfig base = score_base();
  base.decay = 0.3;
  const auto grid = make_grid(base, {}, 1);
  ASSERT_EQ(grid.size(), 1u);
  EXPECT_DOUBLE_EQ(grid.config(0).decay, 0.3);
}

TEST(CartesianProduct, ConfigsOverlayTheBase) {
  tracking::TrackerConfig base;
  base.max_age = 9;
  const auto grid = make_grid(base, {parse_axis("activation=none,0.5")}, 10);
  EXPECT_FALSE(grid.config(0).activation_threshold.has_value());
  EXPECT_DOUBLE_EQ(*grid.config(1).activation_threshold, 0.5);
  EXPECT_EQ(grid.config(1).max_age, 9);
}

TEST(GridFile, StringsArraysAndNullsGiveAxesInFileOrder) {
  const auto j = nlohmann::ordered_json::parse(
      R"({"score_update": ["mul", "max"], "decay": "0:0.1:0.05", "activation": [null, 0.5], "max_age": "3,5"})");
  const auto axes = axes_from_json(j, "grid.json");
  ASSERT_EQ(axes.size(), 4u);
  EXPECT_EQ(axes[0].name, "score_update");
  EXPECT_EQ(axes[1].values, (Values{"0", "0.05", "0.1"}));
  EXPECT_EQ(axes[2].name, "activation_threshold");
  EXPECT_EQ(axes[2].values, (Values{"none", "0.5"}));
  EXPECT_EQ(axes[3].values, (Values{"3", "5"}));
  EXPECT_THROW(axes_from_json(nlohmann::ordered_json::parse(R"({"decay": []})"), "g"), ConfigError);
  EXPECT_THROW(axes_from_json(nlohmann::ordered_json::parse(R"([1])"), "g"), ConfigError);
  EXPECT_THROW(axes_from_json(nlohmann::ordered_json::parse(R"({"decay": {"a": 1}})"), "g"), ConfigError);
}

TEST(Sharding, ShardsPartitionTheGrid) {
  const auto grid =
      make_grid(score_base(), {parse_axis("decay=0:0.4:0.05"), parse_axis("score_update=mul,max")}, 100);
  for (std::uint64_t n : {1u, 2u, 3u, 7u, 40u}) {
    std::multiset<std::uint64_t> all;
    for (std::uint64_t i = 0; i < n; ++i) {
      const Shard s{i, n};
      for (std::uint64_t k = 0; k < grid.size(); ++k)
        if (s.contains(k)) all.insert(k);
    }
    ASSERT_EQ(all.size(), grid.size()) << n;
    for (std::uint64_t k = 0; k < grid.size(); ++k) EXPECT_EQ(all.count(k), 1u);
  }
}

TEST(Sharding, ShardSpecIsParsedAndChecked) {
  const auto s = parse_shard("2/5");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 5u);
  for (const char* bad : {"5/5", "1", "a/2", "1/0", "/2", "1/", "-1/3", "1/2x"}) {
    EXPECT_THROW(parse_shard(bad), ConfigError) << bad;
  }
}

// track refuses --set preset=NAME (it would discard the other settings); a preset axis would discard the
// base config and the other axes the same way.
TEST(GridValidation, APresetAxisIsRefusedAsTrackRefusesSetPreset) {
  for (const char* spec : {"preset=cbmot-score,centerpoint", "preset=cbmot-score"}) {
    try {
      make_grid(score_base(), {parse_axis("decay=0.1,0.2"), parse_axis(spec)}, 100);
      ADD_FAILURE() << spec;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("--config NAME"), std::string::npos) << e.what();
    }
    EXPECT_THROW(make_grid({}, {parse_axis(spec)}, 100), ConfigError) << spec;
  }
}

TEST(GridValidation, AnAxisRepeatedInAGridFileIsRefusedAsARepeatedGridIs) {
  scoretrack::testing::TempDir dir;
  const auto file = dir.write("g1.json", R"({"decay": [0.1, 0.2], "max_age": [3], "decay": [0.3]})");
  try {
    load_grid_file(file);
    FAIL() << "a repeated axis was collapsed to its last value";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("g1.json: key 'decay' is given twice"), std::string::npos)
        << e.what();
  }
  // The same name inside an axis' values is no axis of its own.
  EXPECT_EQ(load_grid_file(dir.write("g2.json", R"({"decay": [0.1], "max_age": [3, 4]})")).size(), 2u);
}

}  // namespace
}  // namespace scoretrack::sweep
