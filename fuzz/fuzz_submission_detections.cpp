// The streaming submission reader on detection files (track's input): scan, visitor parse and read().
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "scoretrack/io/submission_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static scoretrack::fuzz::MemFile file;
  const auto path = file.hold({reinterpret_cast<const char*>(data), size});
  scoretrack::fuzz::expect_only_library_errors([&] {
    scoretrack::io::SubmissionReaderOptions options;
    // Small blocks so that slices and tokens straddle block boundaries, as they do in gigabyte files.
    options.block_size = 64 + (size % 193);
    scoretrack::io::ScanVisitor visitor;
    bool take = false;
    visitor.parse_now = [&](std::string_view) { return take = !take; };
    visitor.on_parsed = [](const scoretrack::io::SampleSlice&, auto) {};
    scoretrack::io::SubmissionReader reader(path, options, visitor);
    for (const auto& sample : reader.samples()) reader.read(sample);
  });
  return 0;
}
