// Each --distance-rounding mode against numpy running on that BLAS and kernel. The reference files are
// written by scripts/numpy_center_distances.py under the BLAS each mode names; scripts/test.sh runs
// scripts/test_distance_rounding.sh, which makes them and runs this test with
// SCORETRACK_NUMPY_DISTANCES=MODE=FILE,MODE=FILE,... Without that variable the test is skipped.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "scoretrack/eval/center_distance.hpp"

namespace scoretrack::eval {
namespace {

struct Case {
  std::size_t n = 0, m = 0;
  std::vector<double> gx, gy, px, py, distance, hypot;  // distance/hypot row-major n x m
};

double hex(const std::string& s) {
  return std::strtod(s.c_str(), nullptr);
}

std::vector<Case> read_cases(const std::string& path, std::string& blas) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::vector<Case> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.starts_with("# blas ")) {
      blas = line.substr(7);
      continue;
    }
    std::istringstream head(line);
    std::string word;
    Case c;
    head >> word >> c.n >> c.m;
    if (word != "case") continue;
    std::string a, b;
    for (std::size_t i = 0; i < c.n; ++i) {
      in >> a >> b;
      c.gx.push_back(hex(a));
      c.gy.push_back(hex(b));
    }
    for (std::size_t j = 0; j < c.m; ++j) {
      in >> a >> b;
      c.px.push_back(hex(a));
      c.py.push_back(hex(b));
    }
    for (auto* v : {&c.distance, &c.hypot}) {
      for (std::size_t k = 0; k < c.n * c.m; ++k) {
        in >> a;
        v->push_back(hex(a));
      }
    }
    std::getline(in, line);
    out.push_back(std::move(c));
  }
  return out;
}

// Entries of `cases` where `mode` differs from numpy's bits (numpy's hypot for `exact`).
std::size_t mismatches(const std::vector<Case>& cases, DistanceRounding mode, bool against_hypot,
                       std::size_t* total) {
  std::size_t bad = 0;
  for (const Case& c : cases) {
    for (std::size_t i = 0; i < c.n; ++i) {
      for (std::size_t j = 0; j < c.m; ++j) {
        const double d =
            center_distance(c.gx[i], c.gy[i], squared_norm(c.gx[i], c.gy[i]), c.px[j], c.py[j],
                            squared_norm(c.px[j], c.py[j]), product_rounding(mode, c.n, c.m, i, j));
        const auto& want = against_hypot ? c.hypot : c.distance;
        bad += d == want[i * c.m + j] ? 0 : 1;
        ++*total;
      }
    }
  }
  return bad;
}

TEST(DistanceRoundingVsNumpy, EachModeEqualsNumpyOnItsBlasBitForBit) {
  const char* spec = std::getenv("SCORETRACK_NUMPY_DISTANCES");
  if (!spec || !*spec) GTEST_SKIP() << "run by scripts/test_distance_rounding.sh";
  std::istringstream items(spec);
  std::string item;
  std::size_t files = 0;
  while (std::getline(items, item, ',')) {
    const auto eq = item.find('=');
    ASSERT_NE(eq, std::string::npos) << item;
    const auto mode = parse_distance_rounding(item.substr(0, eq));
    ASSERT_TRUE(mode) << item;
    std::string blas;
    const auto cases = read_cases(item.substr(eq + 1), blas);
    ASSERT_FALSE(cases.empty()) << item;
    std::size_t total = 0;
    const bool hypot = *mode == DistanceRounding::exact;
    const std::size_t bad = mismatches(cases, *mode, hypot, &total);
    EXPECT_EQ(bad, 0u) << item << " (numpy on " << blas << ")";
    // The data must tell the BLAS families apart, or the check above would prove nothing.
    std::ostringstream others;
    std::size_t fewest_other = SIZE_MAX;
    for (const auto other : {DistanceRounding::openblas_avx2, DistanceRounding::openblas_avx512,
                             DistanceRounding::reference_blas}) {
      if (other == *mode) continue;
      std::size_t n = 0;
      const std::size_t other_bad = mismatches(cases, other, hypot, &n);
      others << " " << distance_rounding_name(other) << " " << other_bad << "/" << n;
      fewest_other = std::min(fewest_other, other_bad);
    }
    EXPECT_GT(fewest_other, 0u) << item << ": some other mode agrees with numpy on every entry";
    std::cout << "[ numpy on " << blas << " ] " << distance_rounding_name(*mode) << " " << bad << "/" << total
              << " differ; other modes:" << others.str() << "\n";
    ++files;
  }
  EXPECT_GT(files, 0u);
}

}  // namespace
}  // namespace scoretrack::eval
