// read_tracking_submission parses on worker threads: the results and the reported error must be those of
// a serial read with io::SubmissionReader, whatever the thread count and however the batches finish.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <string>

#include "fake_nuscenes.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/eval/tracking_results.hpp"
#include "scoretrack/io/submission_reader.hpp"

namespace scoretrack::eval {
namespace {

using testing::TempDir;

// About 3.5 MB: several of the reader's 1 MB batches. Sample k has 150 boxes; every 7th box has a numeric
// tracking id and every 5th a Python-written NaN/Infinity velocity.
std::string submission_text(int samples, bool with_meta = true) {
  std::string t = with_meta ? R"({"meta":{"use_lidar":true},"results":{)" : R"({"results":{)";
  for (int s = 0; s < samples; ++s) {
    if (s) t += ',';
    const std::string token = "sample" + std::to_string(s);
    t += '"' + token + "\":[";
    for (int b = 0; b < 150; ++b) {
      if (b) t += ',';
      const double x = s * 1.25 + b * 0.001953125;
      t += R"({"sample_token":")" + token + R"(","translation":[)" + std::to_string(x) + ",2.5,0.25]";
      t += R"(,"size":[1.5,4.0,1.75],"rotation":[0.5,0.5,0.5,0.5],"velocity":)";
      t += b % 5 == 0 ? "[NaN,-Infinity]" : "[0.125,-0.5]";
      t += R"(,"tracking_id":)";
      t += b % 7 == 0 ? std::to_string(b * 3) : '"' + std::to_string(s * 1000 + b) + '"';
      t += R"(,"tracking_name":")";
      t += b % 3 ? "car" : "pedestrian";
      t += R"(","tracking_score":)" + std::to_string(0.001 * b) + R"(,"num_pts":)" + std::to_string(b % 4) +
           "}";
    }
    t += ']';
  }
  return t + "}}";
}

std::filesystem::path write(const TempDir& dir, const std::string& name, const std::string& text) {
  const auto p = dir.path() / name;
  std::ofstream(p) << text;
  return p;
}

// The error message of reading `path` with `threads` parse threads ("" if it reads).
std::string read_error(const std::filesystem::path& path, unsigned threads) {
  try {
    read_tracking_submission(path, threads);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool same_double(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(TrackingSubmissionRead, EqualsASerialReadForAnyThreadCountWithAndWithoutShapes) {
  TempDir dir;
  const auto path = write(dir, "sub.json", submission_text(160));
  io::SubmissionReaderOptions opts;
  opts.kind = io::SubmissionKind::tracking;
  opts.rotation_norm_tolerance = -1;
  opts.reject_negative_sizes = false;
  opts.reject_beyond_float32 = false;
  opts.allow_non_finite_velocity = true;
  io::SubmissionReader serial(path, opts);
  ASSERT_EQ(serial.samples().size(), 160u);
  for (const unsigned threads : {1u, 2u, 5u}) {
    for (const bool with_shapes : {false, true}) {
      const TrackingResults r = read_tracking_submission(path, threads, with_shapes);
      EXPECT_EQ(r.shapes.size(), with_shapes ? 160u : 0u);
      EXPECT_EQ(r.meta_json, R"({"use_lidar":true})");
      ASSERT_EQ(r.samples.size(), 160u);
      for (const auto& slice : serial.samples()) {
        const auto boxes = serial.read(slice);
        const auto it = r.samples.find(slice.token);
        ASSERT_NE(it, r.samples.end()) << slice.token;
        ASSERT_EQ(it->second.size(), boxes.size());
        for (std::size_t i = 0; i < boxes.size(); ++i) {
          const auto& a = boxes[i];
          const auto& b = it->second[i];
          for (int k = 0; k < 3; ++k) EXPECT_TRUE(same_double(a.translation[k], b.translation[k]));
          if (with_shapes) {
            const BoxShape& s = r.shapes.at(slice.token).at(i);
            for (int k = 0; k < 3; ++k) EXPECT_TRUE(same_double(a.size[k], s.size[k]));
            for (int k = 0; k < 4; ++k) EXPECT_TRUE(same_double(a.rotation[k], s.rotation[k]));
          }
          EXPECT_EQ(b.tracking_id, std::string(a.tracking_id));
          EXPECT_EQ(b.name, a.name);
          EXPECT_TRUE(same_double(a.score, b.score));
          EXPECT_EQ(b.num_pts, a.num_pts);
        }
      }
    }
  }
}

TEST(TrackingSubmissionRead, TheFirstBadSampleInFileOrderIsReported) {
  TempDir dir;
  std::string text = submission_text(160);
  // A bad box early on, and one in the last sample (which a worker may reach first).
  const auto bad = [&](const std::string& token, const std::string& field) {
    const auto at = text.find(R"({"sample_token":")" + token + '"');
    ASSERT_NE(at, std::string::npos);
    const auto f = text.find(field, at);
    text.replace(f, field.size(), "\"tracking_score\":\"high\"");
  };
  bad("sample159", "\"tracking_score\":0.000000");
  bad("sample3", "\"tracking_score\":0.000000");
  const auto path = write(dir, "bad.json", text);
  for (const unsigned threads : {1u, 2u, 5u}) {
    const std::string e = read_error(path, threads);
    EXPECT_NE(e.find("bad.json"), std::string::npos) << e;
    EXPECT_NE(e.find("sample sample3, box 0"), std::string::npos) << e;
    EXPECT_NE(e.find("\"tracking_score\" must be a finite number"), std::string::npos) << e;
  }
}

TEST(TrackingSubmissionRead, StructureErrorsAndAMissingMetaComeBeforeBadBoxes) {
  TempDir dir;
  std::string text = submission_text(40, false);
  const auto f = text.find("\"num_pts\":1");
  text.replace(f, 11, "\"num_pts\":\"x\"");
  const auto no_meta = write(dir, "nometa.json", text);
  // The same bad box, and a duplicate sample at the end: the scan's error wins.
  text.insert(text.size() - 2, R"(,"sample0":[])");
  const auto duplicate = write(dir, "dup.json", text);
  for (const unsigned threads : {1u, 3u}) {
    EXPECT_NE(read_error(no_meta, threads).find("missing \"meta\" object"), std::string::npos);
    EXPECT_NE(read_error(duplicate, threads).find("duplicate sample token sample0"), std::string::npos)
        << read_error(duplicate, threads);
  }
}

}  // namespace
}  // namespace scoretrack::eval
