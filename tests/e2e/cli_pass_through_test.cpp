// `track` writes every box field it passes through exactly as read, as CenterPoint's pub_test.py and
// CBMOT's main.py do (they json.dump the detection's own lists): rotations that are off unit length are
// not renormalised, and no digit of translation, size or velocity changes.
#include <gtest/gtest.h>

#include <charconv>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../io/test_files.hpp"
#include "cli.hpp"

namespace {

using scoretrack::testing::read_file;
using scoretrack::testing::run;
using scoretrack::testing::TempDir;

// Number texts as they appear in the input file: many digits, non-unit quaternions (norm off by ~1e-6).
struct OddBox {
  std::vector<std::string> translation, size, rotation, velocity;
};

const OddBox kBoxes[] = {
    {{"1234.5678901234567", "-987.65432109876543", "0.30000000000000004"},
     {"1.9999999999999998", "4.123456789012345", "1.5000000000000002"},
     {"0.70710678118654757", "0", "0", "0.70710778118654757"},
     {"3.3333333333333335", "-0.1"}},
    {{"1235.0123456789012", "-987.0000000000001", "0.2999999999999999"},
     {"2.0000000000000004", "4.123456789012346", "1.4999999999999998"},
     {"0.99999950000012345", "1.2345678901234567e-7", "-3.0000000000000001e-4", "0.000123456789"},
     {"3.3333333333333330", "-0.09999999999999999"}},
};

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

std::string detection(const OddBox& b, const char* name) {
  return "{\"sample_token\": \"t\", \"translation\": [" + join(b.translation) + "], \"size\": [" +
         join(b.size) + "], \"rotation\": [" + join(b.rotation) + "], \"velocity\": [" + join(b.velocity) +
         "], \"detection_name\": \"" + name + "\", \"detection_score\": 0.61234567890123456}";
}

// The shortest text that reads back as the same double: what json.dump (repr) and our writer print.
std::string shortest(const std::string& text) {
  const double v = std::stod(text);
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string written(const char* key, const std::vector<std::string>& values) {
  std::string s = std::string("\"") + key + "\":[";
  for (std::size_t i = 0; i < values.size(); ++i) s += (i ? "," : "") + shortest(values[i]);
  return s + "]";
}

TEST(TrackPassThrough, EveryBoxFieldIsWrittenBitForBitAsRead) {
  TempDir dir;
  // Frame 0 starts a track with box 0; frame 1's box 1 continues it (a matched tracklet takes the new
  // detection's box in both references).
  const auto det = dir.write("det.json", "{\"results\": {\"f0\": [" + detection(kBoxes[0], "car") +
                                             "], \"f1\": [" + detection(kBoxes[1], "car") + "]}}");
  const auto frames =
      dir.write("frames.json", R"({"frames": [{"token": "f0", "timestamp": 10.0, "first": true},
      {"token": "f1", "timestamp": 10.5, "first": false}]})");
  for (const char* preset : {"centerpoint", "cbmot-count", "cbmot-score"}) {
    const auto out = (dir.path() / (std::string(preset) + ".json")).string();
    const auto r = run("track --detections " + det.string() + " --frames " + frames.string() + " --config " +
                       preset + " --output " + out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string text = read_file(out);
    const auto j = nlohmann::json::parse(text);
    for (std::size_t f = 0; f < 2; ++f) {
      const auto& boxes = j["results"][f == 0 ? "f0" : "f1"];
      ASSERT_EQ(boxes.size(), 1u) << preset << " frame " << f;
      const OddBox& in = kBoxes[f];
      const std::string box_text = boxes[0].dump(-1, ' ', false, nlohmann::json::error_handler_t::strict);
      // The same doubles...
      for (const auto& [key, values] :
           {std::pair{"translation", &in.translation}, std::pair{"size", &in.size},
            std::pair{"rotation", &in.rotation}, std::pair{"velocity", &in.velocity}}) {
        ASSERT_EQ(boxes[0][key].size(), values->size()) << key;
        for (std::size_t k = 0; k < values->size(); ++k) {
          EXPECT_EQ(boxes[0][key][k].get<double>(), std::stod((*values)[k]))
              << preset << " frame " << f << " " << key << "[" << k << "]";
        }
        // ...and in the output file the shortest text of each, as Python's json.dump writes them.
        EXPECT_NE(text.find(written(key, *values)), std::string::npos)
            << preset << " frame " << f << ": " << written(key, *values) << " not in " << box_text;
      }
    }
    EXPECT_EQ(j["results"]["f0"][0]["tracking_id"], j["results"]["f1"][0]["tracking_id"]) << preset;
  }
}

}  // namespace
