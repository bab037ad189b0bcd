// CenterPoint's frames_meta.json reader.
#include <cstdint>

#include "fuzz_support.hpp"
#include "scoretrack/io/frames.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static scoretrack::fuzz::MemFile file;
  const auto path = file.hold({reinterpret_cast<const char*>(data), size});
  scoretrack::fuzz::expect_only_library_errors([&] { scoretrack::io::read_frames_meta(path); });
  return 0;
}
