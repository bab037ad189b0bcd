#include "scoretrack/sweep/memory_budget.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string_view>
#include <vector>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/sweep/detection_store.hpp"

namespace scoretrack::sweep {
namespace {

// Per-item costs of the structures a sweep holds (see DetectionStore, eval::GtBox, eval::SceneTracks).
constexpr std::uint64_t kJsonBytesPerBox = 400;   // CenterPoint/simulated files: 426-434; fewer = safer
constexpr std::uint64_t kGtBytesPerBox = 200;     // GtBox (128) + its heap instance token + vector slack
constexpr std::uint64_t kGtBytesPerSample = 160;  // GtSample + token + index entry
constexpr std::uint64_t kProcessBase = 48ull << 20;
// A job's working set: the evaluation's points of every scene (TrackPoint, 32 bytes, for each written
// and interpolated box), one scene's tracker output (~130 bytes a box), the per-class matching and the
// allocator's per-thread arena. Measured at val scale (2 984 098 detections, 198 324 annotations,
// cbmot-score, decay 0.1/0.2): peak RSS 732 MB with --jobs 1 and 914 MB with --jobs 2, so ~182 MB
// (61 bytes per detection) a job; the constants below allow some headroom for configurations that
// write more boxes.
constexpr std::uint64_t kJobBytesPerDetection = 64;
constexpr std::uint64_t kJobBytesPerGtBox = 64;  // the job's own interpolated GT points
constexpr std::uint64_t kJobBase = 32ull << 20;

std::optional<std::uint64_t> read_number_file(const std::string& path) {
  std::ifstream in(path);
  std::string s;
  if (!(in >> s) || s == "max") return std::nullopt;
  std::uint64_t v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc()) return std::nullopt;
  // cgroup v1 writes "no limit" as a page-rounded LONG_MAX.
  if (v >= (1ull << 62)) return std::nullopt;
  return v;
}

struct Mount {
  std::string root, point, fstype, super_options;
};

std::vector<Mount> cgroup_mounts() {
  std::vector<Mount> out;
  std::ifstream in("/proc/self/mountinfo");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string id, parent, dev, root, point, options, field;
    ls >> id >> parent >> dev >> root >> point >> options;
    while (ls >> field && field != "-") {
    }
    Mount m;
    m.root = root;
    m.point = point;
    ls >> m.fstype >> field >> m.super_options;
    if (m.fstype == "cgroup" || m.fstype == "cgroup2") out.push_back(std::move(m));
  }
  return out;
}

bool has_option(const std::string& options, std::string_view name) {
  std::size_t start = 0;
  while (start <= options.size()) {
    const auto comma = options.find(',', start);
    const auto item = std::string_view(options).substr(start, comma - start);
    if (item == name) return true;
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return false;
}

// Limit minus usage of the cgroup at `dir` and of each ancestor below the mount point.
void cgroup_headroom(const std::string& mount_point, std::string rel, const char* limit_file,
                     const char* usage_file, std::optional<std::uint64_t>& best, std::string* source) {
  while (true) {
    const std::string dir = mount_point + rel;
    const auto limit = read_number_file(dir + "/" + limit_file);
    if (limit) {
      const std::uint64_t usage = read_number_file(dir + "/" + usage_file).value_or(0);
      const std::uint64_t room = *limit > usage ? *limit - usage : 0;
      if (!best || room < *best) {
        best = room;
        if (source) *source = "cgroup limit " + dir + "/" + limit_file;
      }
    }
    if (rel.empty() || rel == "/") return;
    const auto slash = rel.find_last_of('/');
    rel = slash == std::string::npos || slash == 0 ? std::string() : rel.substr(0, slash);
  }
}

}  // namespace

std::uint64_t MemoryEstimate::total(unsigned jobs) const {
  return std::max(load_peak_bytes, shared_bytes + static_cast<std::uint64_t>(jobs) * per_job_bytes);
}

unsigned MemoryEstimate::max_jobs(std::uint64_t limit) const {
  if (load_peak_bytes > limit || shared_bytes + per_job_bytes > limit) return 0;
  const std::uint64_t n = (limit - shared_bytes) / std::max<std::uint64_t>(per_job_bytes, 1);
  return static_cast<unsigned>(std::min<std::uint64_t>(n, 1u << 16));
}

MemoryEstimate estimate_sweep_memory(std::uint64_t detection_file_bytes, std::uint64_t gt_samples,
                                     std::uint64_t gt_boxes) {
  const std::uint64_t boxes = detection_file_bytes / kJsonBytesPerBox;
  const std::uint64_t detections = boxes * sizeof(CompactBox);
  const std::uint64_t gt = gt_boxes * kGtBytesPerBox + gt_samples * kGtBytesPerSample;
  MemoryEstimate e;
  // The ground truth is held twice (whole and split by scene). Reading the detections puts every
  // frame's boxes in a list of its own before copying them into the flat array; the heap keeps most of
  // that second copy resident afterwards, so it counts as shared.
  e.load_peak_bytes = kProcessBase + 2 * gt + 2 * detections;
  e.shared_bytes = e.load_peak_bytes;
  e.per_job_bytes = kJobBase + boxes * kJobBytesPerDetection + gt_boxes * kJobBytesPerGtBox;
  return e;
}

std::optional<std::uint64_t> available_memory_bytes(std::string* source) {
  std::optional<std::uint64_t> best;
  {
    std::ifstream in("/proc/meminfo");
    std::string key, unit;
    std::uint64_t kb = 0;
    while (in >> key >> kb) {
      std::getline(in, unit);
      if (key == "MemAvailable:") {
        best = kb * 1024;
        if (source) *source = "MemAvailable";
        break;
      }
    }
  }
  const auto mounts = cgroup_mounts();
  std::ifstream in("/proc/self/cgroup");
  std::string line;
  while (std::getline(in, line)) {
    const auto c1 = line.find(':');
    const auto c2 = line.find(':', c1 + 1);
    if (c1 == std::string::npos || c2 == std::string::npos) continue;
    const std::string controllers = line.substr(c1 + 1, c2 - c1 - 1);
    const std::string path = line.substr(c2 + 1);
    const bool v2 = controllers.empty();
    if (!v2 && !has_option(controllers, "memory")) continue;
    for (const auto& m : mounts) {
      if (v2 != (m.fstype == "cgroup2")) continue;
      if (!v2 && !has_option(m.super_options, "memory")) continue;
      // The path is relative to the hierarchy's root; the mount shows the subtree below m.root.
      std::string rel = path;
      if (m.root != "/") {
        if (!rel.starts_with(m.root)) continue;
        rel = rel.substr(m.root.size());
      }
      if (rel == "/") rel.clear();
      if (v2)
        cgroup_headroom(m.point, rel, "memory.max", "memory.current", best, source);
      else
        cgroup_headroom(m.point, rel, "memory.limit_in_bytes", "memory.usage_in_bytes", best, source);
    }
  }
  return best;
}

std::uint64_t parse_memory_size(const std::string& text) {
  const auto bad = [&] {
    return ConfigError("--mem: expected a size such as 6G, 6000M or 6000 (MB), got " + in_quotes(text));
  };
  if (text.empty()) throw bad();
  double value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || !std::isfinite(value) || value <= 0) throw bad();
  const std::string unit(ptr, text.data() + text.size());
  double scale = 0;
  std::string u;
  for (const char c : unit) u += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (u.empty() || u == "M" || u == "MB")
    scale = 1 << 20;
  else if (u == "K" || u == "KB")
    scale = 1 << 10;
  else if (u == "G" || u == "GB")
    scale = 1 << 30;
  else if (u == "T" || u == "TB")
    scale = 1ull << 40;
  else
    throw bad();
  return static_cast<std::uint64_t>(value * scale);
}

std::string format_bytes(std::uint64_t bytes) {
  char buf[32];
  if (bytes >= (1ull << 30))
    std::snprintf(buf, sizeof buf, "%.2f GB", static_cast<double>(bytes) / (1ull << 30));
  else
    std::snprintf(buf, sizeof buf, "%.0f MB", static_cast<double>(bytes) / (1ull << 20));
  return buf;
}

}  // namespace scoretrack::sweep
