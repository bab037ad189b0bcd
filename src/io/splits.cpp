#include "scoretrack/io/splits.hpp"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/io/json_parse.hpp"

namespace scoretrack::io {
namespace {

// Scene numbers as inclusive ranges, derived from the devkit's lists (checked by SHA-256 in the tests).
constexpr std::string_view kVal =
    "0003,0012-0018,0035-0036,0038-0039,0092-0110,0221,0268-0278,0329-0332,0344-0346,0519-0524,"
    "0552-0565,0625-0627,0629-0630,0632-0638,0770-0771,0775,0777-0778,0780-0784,0794-0800,0802,"
    "0904-0917,0919-0931,0962-0963,0966-0969,0971-0972,1059-1073";
constexpr std::string_view kTest =
    "0077-0091,0111-0119,0140,0142-0148,0265-0266,0279-0282,0307-0314,0333-0343,0481-0498,0547-0551,"
    "0601-0604,0606-0624,0827-0831,0833-0842,0844-0846,0932-0933,0935-0943,1026-1043";
constexpr std::string_view kMiniTrain = "0061,0553,0655,0757,0796,1077,1094,1100";
constexpr std::string_view kMiniVal = "0103,0916";
constexpr std::string_view kTrainDetect =
    "0001-0002,0041-0076,0161-0168,0170-0176,0190-0196,0199-0200,0202-0204,0206-0214,0254-0264,"
    "0283-0306,0315-0318,0321,0323-0324,0347-0375,0382,0420-0439,0457-0459,0461-0465,0467-0469,"
    "0471-0472,0474-0480,0566,0568,0570-0578,0580,0582-0583,0665-0679,0681,0683-0689,0739-0741,0744,"
    "0746-0747,0749-0752,0757-0765,0767-0769,0868-0873,0875-0878,0880,0882-0903,0945,0947,0949,"
    "0952-0953,0955-0961,0975-0984,0988-0991,1011-1025,1074-1102,1104-1105";
constexpr std::string_view kTrainTrack =
    "0004-0011,0019-0034,0120-0135,0138-0139,0149-0152,0154-0155,0157-0160,0177-0185,0187-0188,"
    "0218-0220,0222,0224-0253,0328,0376-0381,0383-0386,0388-0403,0405-0408,0410-0419,0440-0456,"
    "0499-0502,0504-0515,0517-0518,0525-0539,0541-0546,0584-0600,0639-0664,0695-0698,0700-0701,"
    "0703-0719,0726-0728,0730-0731,0733-0738,0786-0787,0789-0792,0803-0806,0808-0813,0815-0817,"
    "0819-0822,0847-0856,0858,0860-0866,0992,0994-1010,1044-1058,1106-1110";

int to_int(std::string_view s) {
  int v = 0;
  std::from_chars(s.data(), s.data() + s.size(), v);
  return v;
}

void expand(std::string_view ranges, std::vector<std::string>& out) {
  while (!ranges.empty()) {
    const auto comma = ranges.find(',');
    const std::string_view item = ranges.substr(0, comma);
    const auto dash = item.find('-');
    const int first = to_int(item.substr(0, dash));
    const int last = dash == std::string_view::npos ? first : to_int(item.substr(dash + 1));
    for (int n = first; n <= last; ++n) {
      char name[16];
      std::snprintf(name, sizeof name, "scene-%04d", n);
      out.emplace_back(name);
    }
    ranges = comma == std::string_view::npos ? std::string_view{} : ranges.substr(comma + 1);
  }
}

}  // namespace

std::optional<std::vector<std::string>> official_split_scenes(std::string_view split) {
  std::vector<std::string> scenes;
  if (split == "val") {
    expand(kVal, scenes);
  } else if (split == "test") {
    expand(kTest, scenes);
  } else if (split == "mini_train") {
    expand(kMiniTrain, scenes);
  } else if (split == "mini_val") {
    expand(kMiniVal, scenes);
  } else if (split == "train_detect") {
    expand(kTrainDetect, scenes);
  } else if (split == "train_track") {
    expand(kTrainTrack, scenes);
  } else if (split == "train") {
    // The devkit lists train as train_detect followed by train_track.
    expand(kTrainDetect, scenes);
    expand(kTrainTrack, scenes);
  } else {
    return std::nullopt;
  }
  return scenes;
}

std::optional<std::string_view> split_version_suffix(std::string_view split) {
  if (split == "train" || split == "val" || split == "train_detect" || split == "train_track")
    return "trainval";
  if (split == "mini_train" || split == "mini_val") return "mini";
  if (split == "test") return "test";
  return std::nullopt;
}

std::vector<std::string> resolve_split(std::string_view split, std::string_view version,
                                       const std::string& version_dir) {
  if (auto scenes = official_split_scenes(split)) {
    const auto suffix = *split_version_suffix(split);
    if (version.size() < suffix.size() || version.substr(version.size() - suffix.size()) != suffix) {
      throw ConfigError("split '" + excerpt(split) + "' requires a database version ending in '" +
                        std::string(suffix) + "', got '" + std::string(version) + "'");
    }
    return *scenes;
  }
  const std::filesystem::path path = std::filesystem::path(version_dir) / "splits.json";
  std::ifstream in(path);
  if (!in) {
    throw ConfigError("unknown split '" + excerpt(split) + "': not an official split and no " +
                      path.string() + " to define it");
  }
  nlohmann::json doc;
  try {
    doc = parse_json(in, path.string(), JsonKind::input);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string(), "", std::string("malformed JSON: ") + e.what());
  }
  const auto it = doc.find(std::string(split));
  if (it == doc.end() || !it->is_array()) {
    throw InputError(path.string(), "", "no scene list named '" + excerpt(split) + "'");
  }
  std::vector<std::string> scenes;
  for (const auto& name : *it) {
    if (!name.is_string()) throw InputError(path.string(), excerpt(split), "scene names must be strings");
    scenes.push_back(name.get<std::string>());
  }
  return scenes;
}

}  // namespace scoretrack::io
