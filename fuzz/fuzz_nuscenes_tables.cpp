// The nuScenes table readers: the evaluation's ground-truth loader (TableStream, RecordReader) and the
// frame order from scene.json / sample.json. The input is "SCENE,SCENE,...", then the nine tables
// (scene, sample, sample_annotation, instance, category, sample_data, calibrated_sensor, sensor,
// ego_pose), each part separated by the byte 0x1e; missing parts are empty files.
#include <unistd.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_support.hpp"
#include "scoretrack/eval/ground_truth.hpp"
#include "scoretrack/io/frames.hpp"

namespace {

constexpr std::array<const char*, 9> kTables = {"scene",    "sample",      "sample_annotation", "instance",
                                                "category", "sample_data", "calibrated_sensor", "sensor",
                                                "ego_pose"};

std::filesystem::path database_root() {
  static const std::filesystem::path root = [] {
    auto p =
        std::filesystem::temp_directory_path() / ("scoretrack-fuzz-tables-" + std::to_string(::getpid()));
    std::filesystem::create_directories(p / "v");
    return p;
  }();
  return root;
}

std::vector<std::string_view> split(std::string_view text, char sep) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const auto at = text.find(sep, start);
    parts.push_back(text.substr(start, at == text.npos ? text.npos : at - start));
    if (at == text.npos) return parts;
    start = at + 1;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto parts = split({reinterpret_cast<const char*>(data), size}, '\x1e');
  std::vector<std::string> scenes;
  for (const auto name : split(parts[0], ',')) scenes.emplace_back(name);
  const auto root = database_root();
  for (std::size_t i = 0; i < kTables.size(); ++i) {
    std::ofstream out(root / "v" / (std::string(kTables[i]) + ".json"), std::ios::binary | std::ios::trunc);
    if (i + 1 < parts.size())
      out.write(parts[i + 1].data(), static_cast<std::streamsize>(parts[i + 1].size()));
  }
  scoretrack::fuzz::expect_only_library_errors([&] {
    scoretrack::io::frames_from_tables(root, "v", scenes, scoretrack::io::SceneSelection::present_only);
  });
  scoretrack::fuzz::expect_only_library_errors([&] {
    scoretrack::eval::GtLoadRequest request;
    request.dataroot = root;
    request.version = "v";
    request.scenes = scenes;
    scoretrack::eval::load_ground_truth(request);
  });
  return 0;
}
