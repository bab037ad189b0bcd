// The evaluation's reader of tracking submissions (eval's input): Python-style NaN velocities, numeric
// tracking ids, num_pts, "meta".
#include <cstdint>

#include "fuzz_support.hpp"
#include "scoretrack/eval/tracking_results.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static scoretrack::fuzz::MemFile file;
  const auto path = file.hold({reinterpret_cast<const char*>(data), size});
  scoretrack::fuzz::expect_only_library_errors([&] { scoretrack::eval::read_tracking_submission(path); });
  return 0;
}
