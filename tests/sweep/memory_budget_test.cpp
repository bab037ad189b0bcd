#include "scoretrack/sweep/memory_budget.hpp"

#include <gtest/gtest.h>

#include "scoretrack/core/error.hpp"
#include "sweep_test_support.hpp"

namespace scoretrack::sweep {
namespace {

using testing::data_flags;
using testing::fresh_dir;
using testing::run_cli;

TEST(MemoryBudget, SizesParseLikeSlurmsMemOption) {
  EXPECT_EQ(parse_memory_size("6G"), 6ull << 30);
  EXPECT_EQ(parse_memory_size("6000M"), 6000ull << 20);
  EXPECT_EQ(parse_memory_size("6000"), 6000ull << 20);  // Slurm: plain numbers are MB
  EXPECT_EQ(parse_memory_size("512k"), 512ull << 10);
  EXPECT_EQ(parse_memory_size("1.5GB"), 3ull << 29);
  for (const char* bad : {"", "G", "-1G", "6X", "0"})
    EXPECT_THROW(parse_memory_size(bad), ConfigError) << bad;
}

TEST(MemoryBudget, MoreJobsNeedMoreAndTheLargestFittingCountIsExact) {
  const auto e = estimate_sweep_memory(1'270'000'000, 6000, 190'000);  // val scale
  EXPECT_GT(e.per_job_bytes, 0u);
  EXPECT_GT(e.total(2), e.total(1));
  EXPECT_GE(e.total(1), e.shared_bytes + e.per_job_bytes);
  const unsigned n = e.max_jobs(e.total(3));
  EXPECT_GE(n, 3u);
  EXPECT_LE(e.total(n), e.total(3));
  EXPECT_GT(e.total(n + 1), e.total(3));
  EXPECT_EQ(e.max_jobs(e.shared_bytes), 0u);
  // Val-scale detections (3M boxes of 80 bytes) dominate what is shared.
  EXPECT_GT(e.shared_bytes, 200ull << 20);
  EXPECT_LT(e.shared_bytes, 1ull << 30);
}

TEST(MemoryBudget, ThisMachineReportsSomeAvailableMemory) {
  std::string source;
  const auto m = available_memory_bytes(&source);
  ASSERT_TRUE(m.has_value());
  EXPECT_GT(*m, 0u);
  EXPECT_FALSE(source.empty());
}

TEST(SweepCommand, PrintsTheMemoryPerJobAndRefusesJobsThatDoNotFit) {
  const auto dir = fresh_dir("cli_mem");
  auto r =
      run_cli("sweep " + data_flags() +
              " --config cbmot-score --grid decay=0.1,0.2 --jobs 2 --mem 4G --out " + (dir / "ok").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("per job"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(--mem)"), std::string::npos) << r.output;

  r = run_cli("sweep " + data_flags() +
              " --config cbmot-score --grid decay=0.1,0.2 --jobs 2 --mem 60M --out " +
              (dir / "small").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--jobs 2 needs about"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "small" / "results.jsonl"));

  r = run_cli("sweep " + data_flags() + " --config cbmot-score --grid decay=0.1 --mem 6X --out " +
              (dir / "bad").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--mem"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace scoretrack::sweep
