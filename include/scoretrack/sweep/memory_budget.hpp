#pragma once
// How much memory a sweep needs, and how much this machine (or a cluster node's limit) has, so that a
// --jobs that cannot fit is refused before the work starts instead of being killed half-way.
#include <cstdint>
#include <optional>
#include <string>

namespace scoretrack::sweep {

// What the sweep holds: the shared inputs once, and each job's working set.
struct MemoryEstimate {
  std::uint64_t shared_bytes = 0;     // detections (compact boxes) + ground truth + process base
  std::uint64_t load_peak_bytes = 0;  // while the detections are read (per-frame lists and the flat array)
  std::uint64_t per_job_bytes = 0;    // one configuration tracked and evaluated at a time
  std::uint64_t total(unsigned jobs) const;
  // The largest job count that fits in `limit` (0 if not even one does).
  unsigned max_jobs(std::uint64_t limit) const;
};

// From the detection file's size (boxes are estimated from it; CenterPoint files take ~430 bytes of
// JSON per box) and the loaded ground truth's samples and boxes.
MemoryEstimate estimate_sweep_memory(std::uint64_t detection_file_bytes, std::uint64_t gt_samples,
                                     std::uint64_t gt_boxes);

// The memory this process may still use: the smallest of MemAvailable (/proc/meminfo) and, for every
// memory cgroup the process is in (v1 and v2, ancestors included), its limit minus its usage. Empty if
// nothing can be read.
std::optional<std::uint64_t> available_memory_bytes(std::string* source = nullptr);

// "6G", "6000M", "512K", "1.5G", a plain number in MB as Slurm's --mem; throws ConfigError.
std::uint64_t parse_memory_size(const std::string& text);

// "1.2 GB" / "350 MB".
std::string format_bytes(std::uint64_t bytes);

}  // namespace scoretrack::sweep
