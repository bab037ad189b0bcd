// Writing the numbers of a tracking file: write_shortest (Dragonbox digits, to_chars's layout) against
// std::to_chars, the baseline in the same run, on 1M values of each kind the files hold: coordinates in
// metres, float32 sizes and scores, small velocities.
#include <benchmark/benchmark.h>

#include <charconv>
#include <random>
#include <vector>

#include "scoretrack/io/shortest_double.hpp"

namespace {

const std::vector<double>& values() {
  static const std::vector<double> v = [] {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> coordinate(-3000, 3000), velocity(-20, 20);
    std::uniform_real_distribution<float> unit(0, 5);
    std::vector<double> out;
    for (int i = 0; i < 1'000'000; ++i) {
      out.push_back(coordinate(rng));
      out.push_back(static_cast<double>(unit(rng)));
      out.push_back(velocity(rng));
    }
    return out;
  }();
  return v;
}

void BM_ToChars(benchmark::State& state) {
  char buf[64];
  for (auto _ : state) {
    std::size_t bytes = 0;
    for (double v : values())
      bytes += static_cast<std::size_t>(std::to_chars(buf, buf + sizeof buf, v).ptr - buf);
    benchmark::DoNotOptimize(bytes);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * values().size()));
}

void BM_WriteShortest(benchmark::State& state) {
  char buf[64];
  for (auto _ : state) {
    std::size_t bytes = 0;
    for (double v : values()) bytes += static_cast<std::size_t>(scoretrack::io::write_shortest(buf, v) - buf);
    benchmark::DoNotOptimize(bytes);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * values().size()));
}

}  // namespace

BENCHMARK(BM_ToChars)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteShortest)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
