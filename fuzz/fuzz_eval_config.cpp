// The devkit-format evaluation config (eval --config).
#include <cstdint>

#include "fuzz_support.hpp"
#include "scoretrack/eval/eval_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static scoretrack::fuzz::MemFile file;
  const auto path = file.hold({reinterpret_cast<const char*>(data), size});
  scoretrack::fuzz::expect_only_library_errors([&] { scoretrack::eval::load_eval_config(path); });
  return 0;
}
