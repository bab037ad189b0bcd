#pragma once
// Shared helpers of the simulator tests: a small simulated dataset in a fresh temporary directory.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "scoretrack/sim/simulate.hpp"

namespace scoretrack::sim::testing {

// Per process: ctest runs each test in a process of its own, two at a time, and a suite's tests share
// its folder name (a name per suite alone let one test's set-up rewrite the files another was reading).
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("scoretrack_sim_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline nlohmann::json read_json(const std::filesystem::path& p) {
  return nlohmann::json::parse(read_bytes(p));
}

inline SimulateOptions small_options(const std::filesystem::path& out, std::uint64_t seed = 7) {
  SimulateOptions o;
  o.out_dir = out;
  o.scenes = 3;
  o.seed = seed;
  o.samples_per_scene = 12;
  o.boxes_per_sample = 120;
  return o;
}

}  // namespace scoretrack::sim::testing
