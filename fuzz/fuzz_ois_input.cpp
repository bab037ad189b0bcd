// The persist command's input (OIS frames with camera poses and detections).
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "scoretrack/persist/ois_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  scoretrack::fuzz::expect_only_library_errors([&] { scoretrack::persist::parse_ois_input(text, "fuzz"); });
  return 0;
}
