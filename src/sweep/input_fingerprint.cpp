#include "scoretrack/sweep/input_fingerprint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <vector>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/input_file.hpp"
#include "scoretrack/core/presets.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/io/json_parse.hpp"

namespace scoretrack::sweep {
namespace {

constexpr std::uintmax_t kHashedBytes = 1 << 20;

// FNV-1a over a range of the file: enough to tell an edited or regenerated file from the original, without
// reading gigabytes of detections on every resume.
std::uint64_t hash_range(std::ifstream& in, std::uintmax_t offset, std::uintmax_t size, std::uint64_t h,
                         const std::filesystem::path& path) {
  std::vector<char> buf(static_cast<std::size_t>(size));
  in.seekg(static_cast<std::streamoff>(offset));
  in.read(buf.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size)
    throw InputError(path.string(), "byte " + std::to_string(offset), "read failed");
  for (const char c : buf) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

nlohmann::ordered_json file_fingerprint(const std::filesystem::path& path, const char* what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path.string(), "", std::string(what) + " does not exist or is not a file");
  const auto size = std::filesystem::file_size(path, ec);
  // Nanoseconds since the Unix epoch (file_clock's own epoch is the library's choice).
  const auto mtime =
      std::chrono::duration_cast<std::chrono::nanoseconds>(
          std::chrono::file_clock::to_sys(std::filesystem::last_write_time(path, ec)).time_since_epoch())
          .count();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "", "cannot open");
  std::uint64_t h = 14695981039346656037ull;
  h = hash_range(in, 0, std::min(size, kHashedBytes), h, path);
  if (size > kHashedBytes) {
    const auto tail = std::min(size - kHashedBytes, kHashedBytes);
    h = hash_range(in, size - tail, tail, h, path);
  }
  nlohmann::ordered_json j;
  j["path"] = std::filesystem::weakly_canonical(path, ec).string();
  j["size"] = size;
  j["mtime"] = static_cast<std::int64_t>(mtime);
  j["hash"] = fmt::format("{:016x}", h);
  return j;
}

}  // namespace

nlohmann::ordered_json input_fingerprint(const SweepInputRequest& r) {
  nlohmann::ordered_json j;
  j["detections"] = file_fingerprint(r.detections, "detection file");
  std::error_code ec;
  j["dataroot"] = std::filesystem::weakly_canonical(r.dataroot, ec).string();
  j["version"] = r.version;
  j["split"] = r.split;
  j["scenes"] = r.scenes;
  // The config as read, not the file: the same config under another name or layout is the same input.
  // Read without load_eval_config's file-beside-preset warning: the load that follows logs it.
  j["eval_config"] =
      r.eval_config.empty()
          ? eval::default_eval_config().source
          : eval::eval_config_from_text(read_config_text(r.eval_config.string(), PresetKind::eval)).source;
  j["camera"] =
      r.camera.empty() ? nlohmann::ordered_json(nullptr) : file_fingerprint(r.camera, "camera file");
  return j;
}

std::optional<nlohmann::ordered_json> read_input_fingerprint(const std::filesystem::path& dir) {
  const auto path = dir / kInputsFile;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  const std::string text = read_input_file(path);  // a folder of that name is named as one
  try {
    auto j = io::parse_json<nlohmann::ordered_json>(text, path.string(), io::JsonKind::input);
    if (!j.is_object()) throw InputError(path.string(), "", "expected an object");
    return j;
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path.string(), "byte " + std::to_string(e.byte), "malformed JSON");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string(), "", e.what());
  }
}

void write_input_fingerprint(const std::filesystem::path& dir, const nlohmann::ordered_json& fingerprint) {
  std::filesystem::create_directories(dir);
  io::write_file_atomically(dir / kInputsFile, fingerprint.dump(2) + "\n");
}

std::string fingerprint_differences(const nlohmann::ordered_json& recorded,
                                    const nlohmann::ordered_json& now) {
  std::vector<std::string> keys;
  for (const auto& [k, v] : now.items()) keys.push_back(k);
  for (const auto& [k, v] : recorded.items())
    if (!now.contains(k)) keys.push_back(k);
  std::string out;
  const auto add = [&](const std::string& name) { out += (out.empty() ? "" : ", ") + name; };
  for (const auto& k : keys) {
    const auto* a = recorded.contains(k) ? &recorded.at(k) : nullptr;
    const auto* b = now.contains(k) ? &now.at(k) : nullptr;
    if (a && b && *a == *b) continue;
    // A file's entries one by one: "detections.size, detections.hash" says how the file changed.
    if (a && b && a->is_object() && b->is_object() && k != "eval_config") {
      for (const auto& [sub, v] : b->items())
        if (!a->contains(sub) || a->at(sub) != v) add(k + "." + sub);
      continue;
    }
    add(k);
  }
  return out;
}

void check_resume_inputs(const std::filesystem::path& dir,
                         const std::optional<nlohmann::ordered_json>& recorded,
                         const nlohmann::ordered_json& now, bool has_rows) {
  if (!recorded) {
    if (!has_rows) return;
    throw ConfigError(concat("sweep: ", dir.string(), " has rows but no ", kInputsFile,
                             " (made by an older scoretrack): they cannot be told from rows of other inputs; "
                             "use a new --out, or copy ",
                             kInputsFile, " from a sweep of these inputs into it if its rows are theirs"));
  }
  const auto diff = fingerprint_differences(*recorded, now);
  if (!diff.empty()) {
    throw ConfigError(concat("sweep: ", dir.string(), " holds rows of other inputs (", diff, " differ from ",
                             (dir / kInputsFile).string(), "): use a new --out for these inputs"));
  }
}

nlohmann::ordered_json check_merge_inputs(const std::vector<std::string>& dirs) {
  std::optional<nlohmann::ordered_json> first;
  for (const auto& d : dirs) {
    const auto fp = read_input_fingerprint(d);
    if (!fp) {
      throw ConfigError(concat("sweep merge: ", d, ": no ", kInputsFile,
                               " (made by an older scoretrack): its rows cannot be told from rows of other "
                               "inputs; copy ",
                               kInputsFile, " from a sweep of its inputs into it if they are the others'"));
    }
    if (!first) {
      first = *fp;
      continue;
    }
    const auto diff = fingerprint_differences(*first, *fp);
    if (!diff.empty()) {
      throw ConfigError(concat("sweep merge: ", d, " holds rows of other inputs than ", dirs.front(), " (",
                               diff, " differ): merge only folders of the same inputs"));
    }
  }
  return *first;
}

}  // namespace scoretrack::sweep
