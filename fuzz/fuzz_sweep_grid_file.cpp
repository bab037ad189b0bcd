// Sweep --grid-file JSON, then the grid checks.
#include <cstdint>

#include "fuzz_support.hpp"
#include "scoretrack/sweep/parameter_grid.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static scoretrack::fuzz::MemFile file;
  const auto path = file.hold({reinterpret_cast<const char*>(data), size});
  scoretrack::fuzz::expect_only_library_errors([&] {
    auto axes = scoretrack::sweep::load_grid_file(path);
    const auto grid = scoretrack::sweep::make_grid(*scoretrack::tracking::preset("cbmot-score"), axes, 10000);
    grid.config(grid.size() - 1);
  });
  return 0;
}
