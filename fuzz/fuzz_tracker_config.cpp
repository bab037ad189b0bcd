// Tracker config files (track --config, sweep --config), including presets and per_class entries.
#include <cstdint>
#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "scoretrack/tracking/tracker_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static scoretrack::fuzz::MemFile file;
  const auto path = file.hold({reinterpret_cast<const char*>(data), size});
  scoretrack::fuzz::expect_only_library_errors([&] {
    auto config = scoretrack::tracking::load_config_file(path.string());
    scoretrack::tracking::validate(config);
    scoretrack::tracking::split_by_class(config);
    // What --dump-config prints must load back.
    const auto again =
        scoretrack::tracking::apply_config_json({}, scoretrack::tracking::to_json(config), "dump");
    (void)again;
  });
  return 0;
}
