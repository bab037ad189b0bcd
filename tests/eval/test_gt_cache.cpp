// The ground-truth cache: entries round-trip exactly, damaged or foreign entries are never used, a
// changed table is a miss, concurrent writers are safe, and eval results are the same with and without.
#include "scoretrack/eval/gt_cache.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "fake_nuscenes.hpp"

namespace scoretrack::eval {
namespace {

using testing::TempDir;

const std::filesystem::path kSamples = std::filesystem::path(SCORETRACK_SOURCE_DIR) / "data_samples";

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A metrics file without its "eval_time" line (the seconds the metric computation took).
std::string metrics(const std::filesystem::path& p) {
  std::string text = slurp(p);
  const auto at = text.find("\"eval_time\"");
  if (at != std::string::npos) text.erase(at, text.find('\n', at) - at);
  return text;
}

int sh(const std::string& command) {
  const int rc = std::system(command.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

GtLoadRequest samples_request(const std::filesystem::path& root = kSamples) {
  return {root, "v1.0-trainval", "val", {}};
}

void expect_same(const GroundTruth& a, const GroundTruth& b) {
  ASSERT_EQ(a.scenes.size(), b.scenes.size());
  EXPECT_EQ(a.split, b.split);
  EXPECT_EQ(a.custom_split, b.custom_split);
  EXPECT_EQ(a.num_samples(), b.num_samples());
  for (std::size_t i = 0; i < a.scenes.size(); ++i) {
    const auto &sa = a.scenes[i], &sb = b.scenes[i];
    EXPECT_EQ(sa.token, sb.token);
    EXPECT_EQ(sa.name, sb.name);
    ASSERT_EQ(sa.samples.size(), sb.samples.size());
    for (std::size_t k = 0; k < sa.samples.size(); ++k) {
      const auto &x = sa.samples[k], &y = sb.samples[k];
      EXPECT_EQ(x.token, y.token);
      EXPECT_EQ(x.timestamp, y.timestamp);
      EXPECT_EQ(x.ego_translation, y.ego_translation);
      ASSERT_EQ(x.boxes.size(), y.boxes.size());
      for (std::size_t n = 0; n < x.boxes.size(); ++n) {
        EXPECT_EQ(x.boxes[n].translation, y.boxes[n].translation);
        EXPECT_EQ(x.boxes[n].size, y.boxes[n].size);
        EXPECT_EQ(x.boxes[n].rotation, y.boxes[n].rotation);
        EXPECT_EQ(x.boxes[n].name, y.boxes[n].name);
        EXPECT_EQ(x.boxes[n].num_pts, y.boxes[n].num_pts);
        EXPECT_EQ(x.boxes[n].instance_token, y.boxes[n].instance_token);
      }
      ASSERT_EQ(x.racks.size(), y.racks.size());
      for (std::size_t n = 0; n < x.racks.size(); ++n) {
        EXPECT_EQ(x.racks[n].translation, y.racks[n].translation);
        EXPECT_EQ(x.racks[n].size, y.racks[n].size);
        EXPECT_EQ(x.racks[n].rotation, y.racks[n].rotation);
      }
    }
  }
}

TEST(GtCache, AnEntryHoldsExactlyTheLoadedGroundTruth) {
  const GroundTruth gt = load_ground_truth(samples_request());
  std::size_t racks = 0;
  for (const auto& s : gt.scenes)
    for (const auto& x : s.samples) racks += x.racks.size();
  ASSERT_GT(racks, 0u);  // the samples have a bicycle rack: racks are round-tripped too
  const std::string key = gt_cache_key(samples_request());
  const auto back = deserialize_ground_truth(serialize_ground_truth(gt, key), key);
  ASSERT_TRUE(back.has_value());
  expect_same(gt, *back);
  EXPECT_TRUE(back->find(gt.scenes[1].samples[3].token).has_value());  // the index is rebuilt
}

TEST(GtCache, DamagedTruncatedOrForeignEntriesAreNeverUsed) {
  const GroundTruth gt = load_ground_truth(samples_request());
  const std::string key = gt_cache_key(samples_request());
  const std::string bytes = serialize_ground_truth(gt, key);
  EXPECT_FALSE(deserialize_ground_truth(bytes, key + "x").has_value());
  EXPECT_FALSE(deserialize_ground_truth(bytes.substr(0, bytes.size() - 1), key).has_value());
  EXPECT_FALSE(deserialize_ground_truth(bytes.substr(0, bytes.size() / 2), key).has_value());
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x20;
  EXPECT_FALSE(deserialize_ground_truth(flipped, key).has_value());
  EXPECT_FALSE(deserialize_ground_truth("", key).has_value());
}

TEST(GtCache, TheKeyChangesWithATableAndWithTheSplit) {
  TempDir dir;
  std::filesystem::copy(kSamples, dir.path(), std::filesystem::copy_options::recursive);
  const std::string before = gt_cache_key(samples_request(dir.path()));
  EXPECT_EQ(before, gt_cache_key(samples_request(dir.path())));
  auto other_split = samples_request(dir.path());
  other_split.scenes = {"scene-0003"};
  EXPECT_NE(before, gt_cache_key(other_split));
  std::ofstream(dir.path() / "v1.0-trainval" / "sample_annotation.json", std::ios::app) << "\n";
  EXPECT_NE(before, gt_cache_key(samples_request(dir.path())));
}

class GtCacheCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::copy(kSamples, dir.path() / "db", std::filesystem::copy_options::recursive);
    ASSERT_EQ(sh(bin() + " -q track --detections " + (dir.path() / "db" / "detections.json").string() +
                 " --frames " + (dir.path() / "db" / "frames_meta.json").string() +
                 " --config cbmot-score --output " + tracks().string()),
              0);
  }
  static std::string bin() { return SCORETRACK_BINARY; }
  std::filesystem::path tracks() const { return dir.path() / "tracks.json"; }
  std::filesystem::path cache() const { return dir.path() / "cache"; }
  // Runs eval into OUT with extra flags; returns its log.
  std::string eval(const std::string& out, const std::string& flags) const {
    const auto log = dir.path() / (out + ".log");
    const int rc = sh(bin() + " eval --results " + tracks().string() + " --dataroot " +
                      (dir.path() / "db").string() + " --split val --output-dir " +
                      (dir.path() / out).string() + " " + flags + " > /dev/null 2> " + log.string());
    EXPECT_EQ(rc, 0) << slurp(log);
    return slurp(log);
  }
  std::size_t entries() const {
    std::size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator(cache())) n += e.path().extension() == ".bin";
    return n;
  }
  TempDir dir;
};

TEST_F(GtCacheCli, ResultsAreIdenticalWithAndWithoutTheCache) {
  const std::string flag = "--cache-dir " + cache().string();
  EXPECT_NE(eval("cold", flag).find("ground truth cached in"), std::string::npos);
  EXPECT_NE(eval("warm", flag).find("ground truth read from the cache"), std::string::npos);
  const std::string off = eval("off", flag + " --no-cache");
  EXPECT_EQ(off.find("cache"), std::string::npos) << off;
  for (const char* f : {"metrics_summary.json", "metrics_details.json"}) {
    const auto plain = metrics(dir.path() / "off" / f);
    ASSERT_GT(plain.size(), 1000u);
    EXPECT_EQ(metrics(dir.path() / "cold" / f), plain) << f;
    EXPECT_EQ(metrics(dir.path() / "warm" / f), plain) << f;
  }
}

TEST_F(GtCacheCli, AChangedTableIsReadAgainAndReplacesTheOldEntry) {
  const std::string flag = "--cache-dir " + cache().string();
  eval("first", flag);
  ASSERT_EQ(entries(), 1u);
  std::ofstream(dir.path() / "db" / "v1.0-trainval" / "sample_annotation.json", std::ios::app) << "\n";
  const std::string log = eval("second", flag);
  EXPECT_NE(log.find("ground truth cached in"), std::string::npos) << log;
  EXPECT_EQ(log.find("read from the cache"), std::string::npos) << log;
  EXPECT_EQ(entries(), 1u);
  EXPECT_NE(eval("third", flag).find("read from the cache"), std::string::npos);
}

TEST_F(GtCacheCli, TwoProcessesWritingTheSameEntryAtOnceLeaveAValidEntry) {
  const std::string cmd = bin() + " -q eval --results " + tracks().string() + " --dataroot " +
                          (dir.path() / "db").string() + " --split val --cache-dir " + cache().string() +
                          " --output-dir ";
  const auto a = dir.path() / "a", b = dir.path() / "b";
  ASSERT_EQ(sh("(" + cmd + a.string() + " > /dev/null & " + cmd + b.string() + " > /dev/null & wait)"), 0);
  EXPECT_EQ(metrics(a / "metrics_summary.json"), metrics(b / "metrics_summary.json"));
  for (const auto& e : std::filesystem::directory_iterator(cache()))
    EXPECT_EQ(e.path().extension(), ".bin") << "left behind: " << e.path();
  EXPECT_EQ(entries(), 1u);
  EXPECT_NE(eval("c", "--cache-dir " + cache().string()).find("read from the cache"), std::string::npos);
  EXPECT_EQ(metrics(dir.path() / "c" / "metrics_summary.json"), metrics(a / "metrics_summary.json"));
}

}  // namespace
}  // namespace scoretrack::eval
