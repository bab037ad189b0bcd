// Sweep --grid specs (NAME=START:STOP:STEP or NAME=V1,V2,...) and --shard, then the grid checks.
#include <cstdint>
#include <string_view>
#include <vector>

#include "fuzz_support.hpp"
#include "scoretrack/sweep/parameter_grid.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  scoretrack::fuzz::expect_only_library_errors([&] { scoretrack::sweep::parse_shard(text); });
  scoretrack::fuzz::expect_only_library_errors([&] {
    // One spec per line, as repeated --grid flags.
    std::vector<scoretrack::sweep::GridAxis> axes;
    std::size_t start = 0;
    while (start <= text.size()) {
      const auto nl = text.find('\n', start);
      axes.push_back(
          scoretrack::sweep::parse_axis(text.substr(start, nl == text.npos ? text.npos : nl - start)));
      if (nl == text.npos) break;
      start = nl + 1;
    }
    const auto grid = scoretrack::sweep::make_grid(*scoretrack::tracking::preset("cbmot-score"), axes, 10000);
    grid.config(grid.size() - 1);
  });
  return 0;
}
