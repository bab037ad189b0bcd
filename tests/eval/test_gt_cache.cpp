// The ground-truth cache: entries round-trip exactly, damaged or foreign entries are never used, a
// changed table is a miss, concurrent writers are safe, and eval results are the same with and without.
#include "scoretrack/eval/gt_cache.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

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
  const std::string off = eval("off", "--no-cache");  // --cache-dir with it is refused (CLI test)
  EXPECT_EQ(off.find("cache"), std::string::npos) << off;
  EXPECT_EQ(entries(), 1u);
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

// The one entry file of the cache.
std::filesystem::path only_entry(const std::filesystem::path& cache) {
  std::vector<std::filesystem::path> found;
  for (const auto& e : std::filesystem::directory_iterator(cache))
    if (e.path().extension() == ".bin") found.push_back(e.path());
  EXPECT_EQ(found.size(), 1u);
  return found.empty() ? cache / "none.bin" : found.front();
}

TEST_F(GtCacheCli, AnEntryThatCannotBeReadFallsBackToTheTablesWithAWarningNamingIt) {
  const std::string flag = "--cache-dir " + cache().string();
  eval("first", flag);
  const auto entry = only_entry(cache());
  const auto reference = metrics(dir.path() / "first" / "metrics_summary.json");
  const auto check = [&](const std::string& name, const std::string& reason) {
    const std::string log = eval(name, flag);
    EXPECT_NE(log.find(entry.string()), std::string::npos) << name << ": " << log;
    EXPECT_NE(log.find(reason), std::string::npos) << name << ": " << log;
    EXPECT_NE(log.find("reading the tables"), std::string::npos) << name << ": " << log;
    EXPECT_EQ(metrics(dir.path() / name / "metrics_summary.json"), reference) << name;
  };
  // A directory under the entry's name (it cannot be replaced either: one warning for each).
  std::filesystem::remove(entry);
  std::filesystem::create_directories(entry / "inside");
  check("directory", "a directory");
  std::filesystem::remove_all(entry);
  // A FIFO: opening it must neither block nor fail the evaluation.
  ASSERT_EQ(sh("mkfifo " + entry.string()), 0);
  check("fifo", "not a regular file");
  std::filesystem::remove(entry);
  // A symlink loop: open() fails with ELOOP.
  std::filesystem::create_symlink(entry, entry);
  check("loop", "unreadable");
  std::filesystem::remove(entry);
  // No permission (root reads it anyway).
  if (::geteuid() != 0) {
    eval("rewrite", flag);
    std::filesystem::permissions(entry, std::filesystem::perms::none);
    check("no_permission", "Permission denied");
  }
}

// A Slurm array or `parallel -j 8` on one cache folder: first runs at once, some killed at arbitrary
// points. Whatever the interleaving, every finished evaluation has the metrics of the tables, and the
// cache holds one valid entry or none.
TEST_F(GtCacheCli, EightConcurrentEvalsWithKillsNeverGiveWrongMetrics) {
  eval("reference", "--no-cache");
  const auto reference = metrics(dir.path() / "reference" / "metrics_summary.json");
  ASSERT_GT(reference.size(), 1000u);
  const std::string cmd = bin() + " -q eval --results " + tracks().string() + " --dataroot " +
                          (dir.path() / "db").string() + " --split val --cache-dir " + cache().string() +
                          " --output-dir " + (dir.path() / "run").string();
  for (int round = 0; round < 2; ++round) {  // a cold cache, then a warm one
    std::string script;
    for (int i = 0; i < 8; ++i)
      script += cmd + std::to_string(i) + " >/dev/null 2>&1 & p" + std::to_string(i) + "=$!; ";
    // Kills at several points of the runs (which point each one hits does not matter to the checks).
    script += "kill -9 $p1; sleep 0.05; kill -9 $p3; sleep 0.1; kill -9 $p5; sleep 0.2; kill -9 $p7; ";
    for (int i = 0; i < 8; ++i)
      script += "wait $p" + std::to_string(i) + "; echo $? > " +
                (dir.path() / ("rc" + std::to_string(i))).string() + "; ";
    sh("sh -c '" + script + "' 2>/dev/null");
    for (int i = 0; i < 8; ++i) {
      const auto out = dir.path() / ("run" + std::to_string(i));
      const int rc = std::stoi(slurp(dir.path() / ("rc" + std::to_string(i))));
      if (i % 2 == 0) {
        EXPECT_EQ(rc, 0) << "round " << round << " run " << i;
      }
      if (rc == 0) {
        EXPECT_EQ(metrics(out / "metrics_summary.json"), reference) << "round " << round << " run " << i;
      } else {
        EXPECT_EQ(rc, 137) << "round " << round << " run " << i;  // SIGKILL
        // A killed run leaves its outputs whole or not at all.
        if (std::filesystem::exists(out / "metrics_summary.json")) {
          EXPECT_EQ(metrics(out / "metrics_summary.json"), reference) << "round " << round << " run " << i;
        }
      }
      std::filesystem::remove_all(out);
    }
    std::size_t bins = 0;
    for (const auto& e : std::filesystem::directory_iterator(cache())) {
      const std::string name = e.path().filename().string();
      if (name.starts_with(".")) continue;  // a killed writer's named temporary file, where there is one
      EXPECT_EQ(e.path().extension(), ".bin") << "left behind: " << e.path();
      bins += 1;
    }
    EXPECT_LE(bins, 1u);
  }
  // Whatever the runs left, the next evaluation has the reference metrics.
  eval("after", "--cache-dir " + cache().string());
  EXPECT_EQ(metrics(dir.path() / "after" / "metrics_summary.json"), reference);
}

// Readers while the entry is replaced again and again (by rename, as writers do) with a damaged and a
// good version: a reader sees one whole version, uses the good one and falls back on the damaged one.
TEST_F(GtCacheCli, ReadersRacingReplacementsOfTheEntryGetTheMetricsOfTheTables) {
  const std::string flag = "--cache-dir " + cache().string();
  eval("reference", flag);
  const auto reference = metrics(dir.path() / "reference" / "metrics_summary.json");
  const auto entry = only_entry(cache());
  std::string damaged = slurp(entry);
  damaged[damaged.size() / 2] = static_cast<char>(damaged[damaged.size() / 2] ^ 0x5A);
  std::ofstream(dir.path() / "damaged.bin", std::ios::binary) << damaged;
  std::filesystem::copy_file(entry, dir.path() / "good.bin");
  const std::string cmd = bin() + " -q eval --results " + tracks().string() + " --dataroot " +
                          (dir.path() / "db").string() + " --split val " + flag + " --output-dir " +
                          (dir.path() / "race").string();
  const std::string tmp = (cache() / ".swap").string();
  std::string script = "( for k in 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20; do cp " +
                       (dir.path() / "damaged.bin").string() + " " + tmp + "; mv " + tmp + " " +
                       entry.string() + "; cp " + (dir.path() / "good.bin").string() + " " + tmp + "; mv " +
                       tmp + " " + entry.string() + "; done ) & w=$!; ";
  for (int i = 0; i < 8; ++i)
    script += cmd + std::to_string(i) + " >/dev/null 2>&1 & p" + std::to_string(i) + "=$!; ";
  for (int i = 0; i < 8; ++i)
    script += "wait $p" + std::to_string(i) + " || echo " + std::to_string(i) + "; ";
  script += "wait $w";
  const std::string failed_runs = [&] {
    const auto listing = dir.path() / "failed.txt";
    sh("sh -c '" + script + "' > " + listing.string() + " 2>/dev/null");
    return slurp(listing);
  }();
  EXPECT_EQ(failed_runs, "");
  for (int i = 0; i < 8; ++i)
    EXPECT_EQ(metrics(dir.path() / ("race" + std::to_string(i)) / "metrics_summary.json"), reference) << i;
}

}  // namespace
}  // namespace scoretrack::eval
