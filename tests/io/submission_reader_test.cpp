#include "scoretrack/io/submission_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scoretrack/core/error.hpp"
#include "test_files.hpp"

namespace scoretrack::io {
namespace {

using scoretrack::testing::TempDir;

std::string det(const std::string& extra_or_override = "", const std::string& name = "car") {
  std::string box = R"({"sample_token": "s1", "translation": [1.5, 2.5, 0.5], "size": [2, 4.5, 1.6], )"
                    R"("rotation": [1, 0, 0, 0], "velocity": [0.5, -1], "detection_name": ")" +
                    name + R"(", "detection_score": 0.75, "attribute_name": "vehicle.moving")";
  return box + extra_or_override + "}";
}

std::string file_with(const std::string& boxes) {
  return R"({"results": {"s1": [)" + boxes + R"(], "s2": []}, "meta": {"use_lidar": true}})";
}

// The message of the InputError thrown while reading all samples of `content`.
std::string error_of(const std::string& content) {
  TempDir dir;
  const auto path = dir.write("d.json", content);
  try {
    SubmissionReader r(path);
    for (const auto& s : r.samples()) r.read(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SubmissionReader, AFolderIsNamedAsAFolderNotAFailedRead) {
  TempDir dir;
  try {
    SubmissionReader r(dir.path());
    FAIL() << "a folder was read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir.path().string() + ": is a folder, not a file");
  }
}

TEST(SubmissionReader, IndexesSamplesAndParsesBoxes) {
  TempDir dir;
  const auto path = dir.write("d.json", file_with(det() + ", " + det("", "barrier")));
  SubmissionReader r(path);
  ASSERT_EQ(r.samples().size(), 2u);
  EXPECT_EQ(r.samples()[0].token, "s1");
  ASSERT_TRUE(r.meta_json().has_value());
  EXPECT_EQ(*r.meta_json(), R"({"use_lidar": true})");
  const auto boxes = r.read(*r.find("s1"));
  ASSERT_EQ(boxes.size(), 2u);
  EXPECT_DOUBLE_EQ(boxes[0].translation[1], 2.5);
  EXPECT_DOUBLE_EQ(boxes[0].size[1], 4.5);
  EXPECT_DOUBLE_EQ(boxes[0].velocity[1], -1.0);
  EXPECT_DOUBLE_EQ(boxes[0].score, 0.75);
  EXPECT_EQ(boxes[1].name, ObjectClass::barrier);
  EXPECT_TRUE(r.read(*r.find("s2")).empty());
  EXPECT_EQ(r.find("nope"), nullptr);
}

TEST(SubmissionReader, SamplesLargerThanTheScanBlockAreParsedInPlaceAndByOffset) {
  std::string boxes;
  for (int i = 0; i < 400; ++i) boxes += (i ? ", " : "") + det();
  TempDir dir;
  const auto path = dir.write("d.json", file_with(boxes));
  std::size_t parsed_now = 0;
  ScanVisitor v;
  v.parse_now = [](std::string_view token) { return token == "s1"; };
  v.on_parsed = [&](const SampleSlice&, std::span<const SubmissionBox> b) { parsed_now = b.size(); };
  SubmissionReader r(path, {.block_size = 1000}, v);
  EXPECT_EQ(parsed_now, 400u);
  EXPECT_EQ(r.read(*r.find("s1")).size(), 400u);
}

TEST(SubmissionReader, KeepsSlightlyUnnormalisedRotationsAsTheyAre) {
  TempDir dir;
  const auto path = dir.write("d.json", file_with(det(R"(, "rotation": [0.6, 0, 0, 0.8000001])")));
  SubmissionReader r(path);
  const auto q = r.read(r.samples()[0])[0].rotation;
  EXPECT_EQ(q[0], 0.6);
  EXPECT_EQ(q[3], 0.8000001);
}

TEST(SubmissionReader, RejectsNumbersBeyondFloat32WhereTrackersComputeInFloat32) {
  for (const char* field : {R"("translation": [1e300, 0, 0])", R"("translation": [0, -4e38, 0])",
                            R"("size": [1, 1e39, 1])", R"("velocity": [0, 1e300])"}) {
    const auto msg = error_of(file_with(det() + ", " + det(std::string(", ") + field)));
    EXPECT_NE(msg.find("sample s1, box 1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("beyond the float32 range"), std::string::npos) << msg;
  }
  // The largest float itself is fine, and the eval (double arithmetic) may turn the check off.
  EXPECT_EQ(error_of(file_with(det(R"(, "translation": [3.4028234e38, 0, 0])"))), "");
  TempDir dir;
  const auto path = dir.write("d.json", file_with(det(R"(, "translation": [1e300, 0, 0])")));
  SubmissionReader r(path, {.reject_beyond_float32 = false});
  EXPECT_EQ(r.read(r.samples()[0])[0].translation[0], 1e300);
}

TEST(SubmissionReader, QuotesOnlyAShortPrefixOfAHugeToken) {
  const std::string token(10'000'000, 'a');
  const auto msg = error_of(R"({"results": {")" + token + R"(": [)" + det("", "plane") + "]}}");
  EXPECT_LT(msg.size(), 300u) << msg.substr(0, 300);
  EXPECT_NE(msg.find("aaaa... (10000000 bytes), box 0"), std::string::npos) << msg;
  const std::string name(5000, 'x');
  const auto msg2 = error_of(file_with(det("", name)));
  EXPECT_LT(msg2.size(), 300u);
  EXPECT_NE(msg2.find("(5000 bytes)"), std::string::npos) << msg2;
  // The attribute name, read where the detection fields are (track --fuse, sweep).
  TempDir dir;
  const auto path = dir.write("d.json", file_with(det(R"(, "attribute_name": ")" + name + "\"")));
  SubmissionReaderOptions options;
  options.read_detection_fields = true;
  SubmissionReader r(path, options);
  try {
    r.read(r.samples()[0]);
    ADD_FAILURE() << "an unknown attribute name was accepted";
  } catch (const InputError& e) {
    const std::string msg3 = e.what();
    EXPECT_LT(msg3.size(), 300u);
    EXPECT_NE(msg3.find("unknown attribute name"), std::string::npos) << msg3;
  }
}

TEST(SubmissionReader, ErrorsNameFileSampleAndBox) {
  const auto msg = error_of(file_with(det() + ", " + det(R"(, "size": [1, -2, 1])")));
  EXPECT_NE(msg.find("d.json"), std::string::npos) << msg;
  EXPECT_NE(msg.find("sample s1, box 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("negative size"), std::string::npos) << msg;
}

TEST(SubmissionReader, RejectsEachKindOfBadBox) {
  EXPECT_NE(error_of(file_with(det(R"(, "rotation": [2, 0, 0, 0])"))).find("norm"), std::string::npos);
  EXPECT_NE(error_of(file_with(det("", "plane"))).find("unknown class name \"plane\""), std::string::npos);
  EXPECT_NE(error_of(file_with(det(R"(, "translation": [1, 2])"))).find("3 elements"), std::string::npos);
  EXPECT_NE(error_of(file_with(det(R"(, "translation": [1, "2", 3])"))).find("numbers"), std::string::npos);
  EXPECT_NE(error_of(file_with(det(R"(, "detection_score": "high")"))).find("detection_score"),
            std::string::npos);
  EXPECT_NE(error_of(file_with(R"({"translation": [1, 2, 3]})")).find("missing field \"size\""),
            std::string::npos);
  EXPECT_NE(error_of(file_with(R"([1, 2])")).find("JSON object"), std::string::npos);
  // Python's NaN token is named as such, with the field, not reported as malformed JSON.
  EXPECT_NE(error_of(file_with(det(R"(, "velocity": [NaN, 0])")))
                .find("\"velocity\" must hold finite numbers (found NaN"),
            std::string::npos);
  EXPECT_NE(error_of(file_with(det(R"(, "velocity": [1e999, 0])"))).find("sample s1"), std::string::npos);
}

TEST(SubmissionReader, RejectsBadFileStructureWithAByteOffset) {
  EXPECT_NE(error_of("").find("empty file"), std::string::npos);
  EXPECT_NE(error_of("   \n").find("empty file"), std::string::npos);
  EXPECT_NE(error_of(R"({"meta": {}})").find("no \"results\""), std::string::npos);
  EXPECT_NE(error_of(R"({"results": {"s1": [], "s1": []}})").find("duplicate sample token s1"),
            std::string::npos);
  const auto truncated = error_of(R"({"results": {"s1": [{"a": 1}, )");
  EXPECT_NE(truncated.find("unexpected end of file"), std::string::npos) << truncated;
  EXPECT_NE(truncated.find("byte"), std::string::npos) << truncated;
  EXPECT_NE(error_of(R"({"results": {"s1": 5}})").find("expected an array"), std::string::npos);
  EXPECT_NE(error_of(R"({"results": {"s1": []}} x)").find("unexpected data"), std::string::npos);
  // Mismatched brackets: either the scan or the parse of the slice rejects it, with a byte offset.
  EXPECT_NE(error_of(R"({"results": {"s1": [{]}})").find("byte"), std::string::npos);
  EXPECT_NE(error_of(R"({"results": {"s1": [{]]}})").find("malformed JSON"), std::string::npos);
}

TEST(SubmissionReader, TrackingKindReadsIdsAndOnlyTrackingClasses) {
  TempDir dir;
  const std::string box =
      R"({"sample_token": "s1", "translation": [1, 2, 3], "size": [1, 1, 1], "rotation": [1, 0, 0, 0], )"
      R"("velocity": [0, 0], "tracking_id": "7", "tracking_name": "car", "tracking_score": 0.5})";
  const auto path = dir.write("t.json", file_with(box));
  SubmissionReader r(path, {.kind = SubmissionKind::tracking});
  const auto b = r.read(r.samples()[0]);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].tracking_id, "7");
  const auto bad =
      dir.write("b.json", file_with(R"({"sample_token": "s1", "translation": [1, 2, 3], "size": [1, 1, 1], )"
                                    R"("rotation": [1, 0, 0, 0], "velocity": [0, 0], "tracking_id": "7", )"
                                    R"("tracking_name": "barrier", "tracking_score": 0.5})"));
  SubmissionReader rb(bad, {.kind = SubmissionKind::tracking});
  EXPECT_THROW(rb.read(rb.samples()[0]), InputError);
}

TEST(SubmissionReader, TrackingKindReadsOptionalNumPtsTruncatedLikePythonInt) {
  TempDir dir;
  auto box = [](const std::string& extra) {
    return R"({"sample_token": "s1", "translation": [1, 2, 3], "size": [1, 1, 1], "rotation": [1, 0, 0, 0], )"
           R"("velocity": [0, 0], "tracking_id": "7", "tracking_name": "car", "tracking_score": 0.5)" +
           extra + "}";
  };
  const auto path = dir.write(
      "t.json", file_with(box("") + "," + box(R"(, "num_pts": 0)") + "," + box(R"(, "num_pts": 12.9)")));
  SubmissionReader r(path, {.kind = SubmissionKind::tracking});
  const auto b = r.read(r.samples()[0]);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[0].num_pts, -1);
  EXPECT_EQ(b[1].num_pts, 0);
  EXPECT_EQ(b[2].num_pts, 12);
  const auto bad = dir.write("b.json", file_with(box(R"(, "num_pts": "many")")));
  SubmissionReader rb(bad, {.kind = SubmissionKind::tracking});
  try {
    rb.read(rb.samples()[0]);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("num_pts"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("box 0"), std::string::npos) << e.what();
  }
}

// What Python's json.dump writes for float('nan') and float('inf'), e.g. the devkit's NaN GT velocities.
TEST(SubmissionReader, PythonNanTokensAreReadAsNanVelocityOnlyWhenAllowed) {
  TempDir dir;
  const std::string box =
      R"({"sample_token": "s1", "translation": [1, 2, 3], "size": [1, 1, 1], "rotation": [1, 0, 0, 0], )"
      R"("velocity": [NaN, -Infinity], "tracking_id": "NaN Infinity", "tracking_name": "car", "tracking_score": 0.5})";
  const auto path = dir.write("t.json", file_with(box));
  SubmissionReader lenient(path, {.kind = SubmissionKind::tracking, .allow_non_finite_velocity = true});
  const auto b = lenient.read(lenient.samples()[0]);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_TRUE(std::isnan(b[0].velocity[0]));
  EXPECT_TRUE(std::isnan(b[0].velocity[1]));
  EXPECT_EQ(b[0].tracking_id, "NaN Infinity");  // tokens inside strings are left alone
  SubmissionReader strict(path, {.kind = SubmissionKind::tracking});
  try {
    strict.read(strict.samples()[0]);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sample s1, box 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("velocity"), std::string::npos) << e.what();
  }
  // NaN elsewhere is an error even when velocities may be NaN.
  const auto bad =
      dir.write("b.json", file_with(R"({"sample_token": "s1", "translation": [1, NaN, 3], )"
                                    R"("size": [1, 1, 1], "rotation": [1, 0, 0, 0], "velocity": [0, 0], )"
                                    R"("tracking_id": "7", "tracking_name": "car", "tracking_score": 0.5})"));
  SubmissionReader rb(bad, {.kind = SubmissionKind::tracking, .allow_non_finite_velocity = true});
  try {
    rb.read(rb.samples()[0]);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("translation"), std::string::npos) << e.what();
  }
}

TEST(SubmissionReader, NumericTrackingIdsAreKeptApartFromStringIds) {
  TempDir dir;
  auto box = [](const std::string& id) {
    return R"({"sample_token": "s1", "translation": [1, 2, 3], "size": [1, 1, 1], "rotation": [1, 0, 0, 0], )"
           R"("velocity": [0, 0], "tracking_id": )" +
           id + R"(, "tracking_name": "car", "tracking_score": 0.5})";
  };
  const auto path = dir.write("t.json", file_with(box("7") + "," + box(R"("7")") + "," + box("7.0")));
  SubmissionReader r(path, {.kind = SubmissionKind::tracking});
  const auto b = r.read(r.samples()[0]);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[0].tracking_id, b[2].tracking_id);  // 7 == 7.0 as Python dict keys
  EXPECT_NE(b[0].tracking_id, b[1].tracking_id);
  EXPECT_EQ(b[1].tracking_id, "7");
  const auto bad = dir.write("b.json", file_with(box("[7]")));
  SubmissionReader rb(bad, {.kind = SubmissionKind::tracking});
  EXPECT_THROW(rb.read(rb.samples()[0]), InputError);
}

TEST(SubmissionReader, SizeAndRotationChecksCanBeSwitchedOff) {
  TempDir dir;
  const auto path =
      dir.write("t.json", file_with(R"({"sample_token": "s1", "translation": [1, 2, 3], )"
                                    R"("size": [-1, 1, 1], "rotation": [0, 0, 0, 0], "velocity": [0, 0], )"
                                    R"("tracking_id": "7", "tracking_name": "car", "tracking_score": 0.5})"));
  SubmissionReader strict(path, {.kind = SubmissionKind::tracking});
  EXPECT_THROW(strict.read(strict.samples()[0]), InputError);
  SubmissionReader lenient(
      path,
      {.kind = SubmissionKind::tracking, .rotation_norm_tolerance = -1, .reject_negative_sizes = false});
  EXPECT_EQ(lenient.read(lenient.samples()[0]).size(), 1u);
}

}  // namespace
}  // namespace scoretrack::io
