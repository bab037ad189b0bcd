#include "scoretrack/eval/gt_cache.hpp"

#include <fcntl.h>
#include <spdlog/spdlog.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <system_error>
#include <type_traits>

#include "scoretrack/core/error.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/io/splits.hpp"

namespace scoretrack::eval {
namespace {

// Bumped whenever the layout below or what load_ground_truth keeps changes.
constexpr std::string_view kMagic = "scoretrack-gt-cache 1\n";

constexpr const char* kTables[] = {"scene",    "sample",      "sample_annotation", "instance",
                                   "category", "sample_data", "calibrated_sensor", "sensor",
                                   "ego_pose"};

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = 0xcbf29ce484222325ull) {
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string hex(std::uint64_t v) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, v >>= 4) s[static_cast<std::size_t>(i)] = kHex[v & 15];
  return s;
}

class Writer {
 public:
  template <typename T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void text(std::string_view s) {
    pod(static_cast<std::uint64_t>(s.size()));
    out_.append(s);
  }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  template <typename T>
  bool pod(T& v) {
    if (in_.size() - pos_ < sizeof v) return false;
    std::memcpy(&v, in_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return true;
  }
  bool text(std::string& s) {
    std::uint64_t n = 0;
    if (!pod(n) || in_.size() - pos_ < n) return false;
    s.assign(in_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  // Element counts are bounded by the bytes left, so a corrupt count cannot allocate wildly.
  bool count(std::uint64_t& n, std::size_t min_element_bytes) {
    return pod(n) && n <= (in_.size() - pos_) / min_element_bytes;
  }
  bool at_end() const { return pos_ == in_.size(); }

 private:
  std::string_view in_;
  std::size_t pos_ = 0;
};

// The whole entry file; nullopt with `why` empty when there is none, or with the reason when there is one
// that cannot be read (a folder, a FIFO, no permission, an I/O error): every such entry is only a miss.
// Entries are replaced by rename, never written in place: an open descriptor reads one whole version.
std::optional<std::string> read_entry(const std::filesystem::path& path, std::string& why) {
  why.clear();
  // O_NONBLOCK: a FIFO under the entry's name must not block the evaluation.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    if (errno != ENOENT) why = concat("unreadable (", std::strerror(errno), ")");
    return std::nullopt;
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    why = concat("unreadable (", std::strerror(errno), ")");
    return std::nullopt;
  }
  if (!S_ISREG(st.st_mode)) {
    why = S_ISDIR(st.st_mode) ? "unreadable (a directory)" : "unreadable (not a regular file)";
    return std::nullopt;
  }
  std::string bytes(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      why = concat("unreadable (", std::strerror(errno), ")");
      return std::nullopt;
    }
    if (n == 0) break;  // shorter than its size said: the checksum rejects it
    done += static_cast<std::size_t>(n);
  }
  bytes.resize(done);
  return bytes;
}

}  // namespace

std::filesystem::path default_cache_dir() {
  if (const char* d = std::getenv("SCORETRACK_CACHE_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return std::filesystem::path(d) / "scoretrack";
  if (const char* d = std::getenv("HOME"); d && *d) return std::filesystem::path(d) / ".cache" / "scoretrack";
  return {};
}

std::string gt_cache_key(const GtLoadRequest& req) {
  const std::filesystem::path dir = req.dataroot / req.version;
  std::error_code ec;
  const auto canonical = std::filesystem::weakly_canonical(dir, ec);
  std::string key = std::string(kMagic);
  key += "dir " + (ec ? dir : canonical).string() + "\n";
  if (req.scenes.empty()) {
    key += "split " + req.split + "\n";
    for (const auto& s : io::resolve_split(req.split, req.version, dir.string())) key += "scene " + s + "\n";
  } else {
    key += "custom\n";
    for (const auto& s : req.scenes) key += "scene " + s + "\n";
  }
  for (const char* t : kTables) {
    const auto path = dir / (std::string(t) + ".json");
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) throw InputError(path.string(), "", "missing table");
    key += concat("table ", t, " ", std::to_string(st.st_size), " ", std::to_string(st.st_mtim.tv_sec), ".",
                  std::to_string(st.st_mtim.tv_nsec), " ", std::to_string(st.st_ino), " ",
                  std::to_string(st.st_dev), "\n");
  }
  return key;
}

std::string serialize_ground_truth(const GroundTruth& gt, const std::string& key) {
  Writer w;
  w.bytes().append(kMagic);
  w.text(key);
  w.text(gt.split);
  w.pod(static_cast<std::uint8_t>(gt.custom_split));
  w.pod(static_cast<std::uint64_t>(gt.scenes.size()));
  for (const auto& scene : gt.scenes) {
    w.text(scene.token);
    w.text(scene.name);
    w.pod(static_cast<std::uint64_t>(scene.samples.size()));
    for (const auto& s : scene.samples) {
      w.text(s.token);
      w.pod(s.timestamp);
      w.pod(s.ego_translation);
      w.pod(static_cast<std::uint64_t>(s.boxes.size()));
      for (const auto& b : s.boxes) {
        w.pod(b.translation);
        w.pod(b.size);
        w.pod(b.rotation);
        w.pod(static_cast<std::uint8_t>(b.name));
        w.pod(static_cast<std::int32_t>(b.num_pts));
        w.text(b.instance_token);
      }
      w.pod(static_cast<std::uint64_t>(s.racks.size()));
      for (const auto& r : s.racks) {
        w.pod(r.translation);
        w.pod(r.size);
        w.pod(r.rotation);
      }
    }
  }
  // A checksum of everything before it: a truncated or damaged entry is never used.
  w.pod(fnv1a(w.bytes()));
  return std::move(w.bytes());
}

std::optional<GroundTruth> deserialize_ground_truth(std::string_view bytes, const std::string& key) {
  if (bytes.size() < kMagic.size() + 8 || bytes.substr(0, kMagic.size()) != kMagic) return std::nullopt;
  const std::string_view body = bytes.substr(0, bytes.size() - 8);
  std::uint64_t checksum = 0;
  std::memcpy(&checksum, bytes.data() + body.size(), 8);
  if (checksum != fnv1a(body)) return std::nullopt;
  Reader r(body.substr(kMagic.size()));
  std::string stored_key;
  if (!r.text(stored_key) || stored_key != key) return std::nullopt;
  GroundTruth gt;
  std::uint8_t custom = 0;
  std::uint64_t scenes = 0;
  if (!r.text(gt.split) || !r.pod(custom) || !r.count(scenes, 24)) return std::nullopt;
  gt.custom_split = custom != 0;
  gt.scenes.resize(scenes);
  for (auto& scene : gt.scenes) {
    std::uint64_t samples = 0;
    if (!r.text(scene.token) || !r.text(scene.name) || !r.count(samples, 48)) return std::nullopt;
    scene.samples.resize(samples);
    for (auto& s : scene.samples) {
      std::uint64_t boxes = 0, racks = 0;
      if (!r.text(s.token) || !r.pod(s.timestamp) || !r.pod(s.ego_translation) || !r.count(boxes, 93))
        return std::nullopt;
      s.boxes.resize(boxes);
      for (auto& b : s.boxes) {
        std::uint8_t name = 0;
        std::int32_t pts = 0;
        if (!r.pod(b.translation) || !r.pod(b.size) || !r.pod(b.rotation) || !r.pod(name) || !r.pod(pts) ||
            !r.text(b.instance_token) || name >= kNumTrackingClasses)
          return std::nullopt;
        b.name = static_cast<ObjectClass>(name);
        b.num_pts = pts;
      }
      if (!r.count(racks, 80)) return std::nullopt;
      s.racks.resize(racks);
      for (auto& k : s.racks)
        if (!r.pod(k.translation) || !r.pod(k.size) || !r.pod(k.rotation)) return std::nullopt;
    }
  }
  if (!r.at_end()) return std::nullopt;
  gt.build_index();
  return gt;
}

GroundTruth load_ground_truth_cached(const GtLoadRequest& req, const GtCacheOptions& options,
                                     GtCacheOutcome* outcome) {
  GtCacheOutcome local;
  GtCacheOutcome& out = outcome ? *outcome : local;
  const std::filesystem::path dir = options.dir.empty() ? default_cache_dir() : options.dir;
  if (!options.enabled || dir.empty()) return load_ground_truth(req);
  if (!std::filesystem::is_directory(req.dataroot / req.version)) return load_ground_truth(req);  // its error
  std::uint64_t table_bytes = 0;
  for (const char* t : kTables) {
    std::error_code ec;
    const auto n = std::filesystem::file_size(req.dataroot / req.version / (std::string(t) + ".json"), ec);
    if (ec) return load_ground_truth(req);  // it names the missing table
    table_bytes += n;
  }
  if (table_bytes < options.min_table_bytes) return load_ground_truth(req);
  const std::string key = gt_cache_key(req);
  // Named by the folder and split (scope) and by the whole key: entries of the same scope made from
  // tables since changed are removed when a new one is written.
  const std::string scope = "gt-" + hex(fnv1a(key.substr(0, key.find("\ntable ")))) + "-";
  out.entry = dir / (scope + hex(fnv1a(key)) + ".bin");
  std::string why;
  if (auto bytes = read_entry(out.entry, why)) {
    if (auto gt = deserialize_ground_truth(*bytes, key)) {
      out.hit = true;
      spdlog::debug("ground truth from cache {}", out.entry.string());
      return std::move(*gt);
    }
    why = "stale or damaged";
  }
  if (!why.empty())
    spdlog::warn("ground-truth cache entry {} is {}; reading the tables", out.entry.string(), why);
  GroundTruth gt = load_ground_truth(req);
  try {
    std::filesystem::create_directories(dir);
    io::write_file_atomically(out.entry, serialize_ground_truth(gt, key));
    out.written = true;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      std::error_code ec;
      if (name.starts_with(scope) && name.ends_with(".bin") && e.path() != out.entry) {
        std::filesystem::remove(e.path(), ec);
      } else if (name.starts_with("." + scope) && name.find(".bin.tmp-") != std::string::npos) {
        // The named temporary file of a writer killed on a filesystem without O_TMPFILE; a day old, it
        // belongs to no live writer.
        const auto age = std::filesystem::file_time_type::clock::now() - e.last_write_time(ec);
        if (!ec && age > std::chrono::hours(24)) std::filesystem::remove(e.path(), ec);
      }
    }
  } catch (const std::exception& e) {
    spdlog::warn("ground-truth cache not written ({}): {}", dir.string(), e.what());
  }
  return gt;
}

}  // namespace scoretrack::eval
