#pragma once
// Shared helpers of the sweep tests: the scoretrack binary, and a small simulated dataset made once per
// test binary with `scoretrack simulate`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../e2e/cli.hpp"

namespace scoretrack::sweep::testing {

using scoretrack::testing::CommandResult;

// The e2e helper, under the name the sweep tests use.
inline CommandResult run_cli(const std::string& args) {
  return scoretrack::testing::run(args);
}

inline std::string read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("scoretrack_sweep_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// 3 val scenes of 10 samples, up to 60 detections each; generated on first use.
inline const std::filesystem::path& simulated_data() {
  static const std::filesystem::path dir = [] {
    const auto d = fresh_dir("data");
    const auto r = run_cli("simulate --out " + d.string() +
                           " --scenes 3 --seed 11 --samples-per-scene 10 --boxes-per-sample 60");
    if (r.exit_code != 0) throw std::runtime_error("scoretrack simulate failed: " + r.output);
    return d;
  }();
  return dir;
}

inline std::string data_flags() {
  const auto& d = simulated_data();
  return "--detections " + (d / "detections.json").string() + " --dataroot " + d.string() +
         " --version v1.0-trainval --split val";
}

}  // namespace scoretrack::sweep::testing
