#include "scoretrack/persist/ois_input.hpp"

#include <gtest/gtest.h>

#include <string>

#include "scoretrack/core/error.hpp"

namespace scoretrack::persist {
namespace {

const std::string kCamera =
    R"("camera": {"K": [[500, 0, 320], [0, 500, 240], [0, 0, 1]], "width": 640, "height": 480})";
const std::string kPose = R"({"translation": [0, 0, 0], "rotation": [1, 0, 0, 0]})";
const std::string kDetection =
    R"({"box": [100, 100, 200, 220], "label": "chair", "score": 0.9, "mean_depth": 2.0, "centroid": [0, 0, 2], "extent": [0.5, 0.5, 0.9]})";

std::string frame(double t, const std::string& detections, const std::string& pose = kPose) {
  return R"({"timestamp": )" + std::to_string(t) + R"(, "world_from_camera": )" + pose +
         R"(, "detections": [)" + detections + "]}";
}

std::string document(const std::string& frames) {
  return "{" + kCamera + R"(, "frames": [)" + frames + "]}";
}

// The error message for a document whose frame 1, detection 2 carries the given detection.
std::string error_for_third_detection(const std::string& bad) {
  const std::string doc =
      document(frame(0, kDetection) + "," + frame(0.1, kDetection + "," + kDetection + "," + bad));
  try {
    parse_ois_input(doc, "frames.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

void expect_names_place(const std::string& message, const std::string& what) {
  EXPECT_NE(message.find("frames.json"), std::string::npos) << message;
  EXPECT_NE(message.find("frame 1"), std::string::npos) << message;
  EXPECT_NE(message.find("detection 2"), std::string::npos) << message;
  EXPECT_NE(message.find(what), std::string::npos) << message;
}

TEST(OisInput, ReadsFramesCameraAndDetections) {
  const auto seqs = parse_ois_input(document(frame(0, kDetection) + "," + frame(0.1, "")), "frames.json");
  ASSERT_EQ(seqs.size(), 1u);
  EXPECT_EQ(seqs[0].name, "default");
  ASSERT_EQ(seqs[0].frames.size(), 2u);
  const OisFrame& f = seqs[0].frames[0];
  EXPECT_EQ(f.camera.K(0, 0), 500.0);
  EXPECT_EQ(f.camera.width, 640.0);
  ASSERT_EQ(f.detections.size(), 1u);
  EXPECT_EQ(f.detections[0].label, "chair");
  EXPECT_EQ(f.detections[0].s_poc, 0.9);
  EXPECT_EQ(f.detections[0].box.y2, 220.0);
  EXPECT_EQ(f.detections[0].extent.z(), 0.9);
  EXPECT_TRUE(seqs[0].frames[1].detections.empty());
}

TEST(OisInput, PoseAsMatrixEqualsPoseAsQuaternion) {
  // 90 degrees about z: quaternion (cos 45, 0, 0, sin 45).
  const double h = std::sqrt(0.5);
  const std::string quat = R"({"translation": [1, 2, 3], "rotation": [)" + std::to_string(h) + ", 0, 0, " +
                           std::to_string(h) + "]}";
  const std::string matrix = "[[0, -1, 0, 1], [1, 0, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]";
  const auto a = parse_ois_input(document(frame(0, "", quat)), "a.json");
  const auto b = parse_ois_input(document(frame(0, "", matrix)), "b.json");
  EXPECT_TRUE(a[0].frames[0].world_from_camera.isApprox(b[0].frames[0].world_from_camera, 1e-6));
  EXPECT_TRUE(
      (b[0].frames[0].world_from_camera * Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(1, 3, 3)));
}

TEST(OisInput, PerFrameCameraOverridesTheTopLevelOne) {
  const std::string f =
      R"({"timestamp": 0, "world_from_camera": )" + kPose +
      R"(, "camera": {"K": [[600, 0, 100], [0, 600, 80], [0, 0, 1]], "width": 200, "height": 160}, "detections": []})";
  const auto seqs = parse_ois_input(document(f), "frames.json");
  EXPECT_EQ(seqs[0].frames[0].camera.K(0, 0), 600.0);
  EXPECT_EQ(seqs[0].frames[0].camera.width, 200.0);
}

TEST(OisInput, SequencesKeepTheirNames) {
  const std::string doc = "{" + kCamera + R"(, "sequences": [{"name": "a", "frames": [)" + frame(0, "") +
                          R"(]}, {"name": "b", "frames": []}]})";
  const auto seqs = parse_ois_input(doc, "frames.json");
  ASSERT_EQ(seqs.size(), 2u);
  EXPECT_EQ(seqs[1].name, "b");
}

TEST(OisInputErrors, NameTheFileFrameDetectionAndField) {
  expect_names_place(error_for_third_detection(R"({"box": [100, 100, 200, 220], "label": "chair"})"),
                     "score");
  expect_names_place(
      error_for_third_detection(
          R"({"box": [100, 100, 200], "label": "chair", "score": 0.9, "mean_depth": 2.0, "centroid": [0, 0, 2], "extent": [0.5, 0.5, 0.9]})"),
      "box");
  expect_names_place(
      error_for_third_detection(
          R"({"box": [200, 100, 100, 220], "label": "chair", "score": 0.9, "mean_depth": 2.0, "centroid": [0, 0, 2], "extent": [0.5, 0.5, 0.9]})"),
      "x1 < x2");
  expect_names_place(
      error_for_third_detection(
          R"({"box": [100, 100, 200, 220], "label": "chair", "score": 1.5, "mean_depth": 2.0, "centroid": [0, 0, 2], "extent": [0.5, 0.5, 0.9]})"),
      "score");
  expect_names_place(
      error_for_third_detection(
          R"({"box": [100, 100, 200, 220], "label": 7, "score": 0.9, "mean_depth": 2.0, "centroid": [0, 0, 2], "extent": [0.5, 0.5, 0.9]})"),
      "label");
  expect_names_place(
      error_for_third_detection(
          R"({"box": [100, 100, 200, 220], "label": "chair", "score": 0.9, "mean_depth": -2.0, "centroid": [0, 0, 2], "extent": [0.5, 0.5, 0.9]})"),
      "mean_depth");
  expect_names_place(
      error_for_third_detection(
          R"({"box": [100, 100, 200, 220], "label": "chair", "score": 0.9, "mean_depth": 2.0, "centroid": [0, 0, -2], "extent": [0.5, 0.5, 0.9]})"),
      "centroid");
  expect_names_place(
      error_for_third_detection(
          R"({"box": [100, 100, 200, 220], "label": "chair", "score": 0.9, "mean_depth": 2.0, "centroid": [0, 0, 2], "extent": [0.5, -0.5, 0.9]})"),
      "extent");
  expect_names_place(
      error_for_third_detection(
          R"({"box": [100, 100, 900, 220], "label": "chair", "score": 0.9, "mean_depth": 2.0, "centroid": [0, 0, 2], "extent": [0.5, 0.5, 0.9]})"),
      "outside the image");
}

std::string error_of(const std::string& doc) {
  try {
    parse_ois_input(doc, "frames.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(OisInputErrors, FrameLevelProblemsNameTheFrame) {
  const std::string bad_quat = R"({"translation": [0, 0, 0], "rotation": [2, 0, 0, 0]})";
  std::string m = error_of(document(frame(0, "") + "," + frame(0.1, "", bad_quat)));
  EXPECT_NE(m.find("frame 1"), std::string::npos) << m;
  EXPECT_NE(m.find("quaternion"), std::string::npos) << m;

  const std::string not_rotation = "[[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]";
  m = error_of(document(frame(0, "", not_rotation)));
  EXPECT_NE(m.find("frame 0"), std::string::npos) << m;
  EXPECT_NE(m.find("not a rotation"), std::string::npos) << m;

  m = error_of(document(frame(1.0, "") + "," + frame(1.0, "")));
  EXPECT_NE(m.find("frame 1"), std::string::npos) << m;
  EXPECT_NE(m.find("timestamp"), std::string::npos) << m;

  m = error_of(R"({"frames": [)" + frame(0, "") + "]}");
  EXPECT_NE(m.find("frame 0"), std::string::npos) << m;
  EXPECT_NE(m.find("camera"), std::string::npos) << m;
}

TEST(OisInputErrors, MalformedOrEmptyDocumentsAreInputErrors) {
  std::string m = error_of(R"({"frames": [{"timestamp": 0,)");
  EXPECT_NE(m.find("frames.json"), std::string::npos) << m;
  EXPECT_NE(m.find("byte"), std::string::npos) << m;
  EXPECT_NE(error_of("").find("empty"), std::string::npos);
  EXPECT_NE(error_of(R"({"frames": [], "sequences": []})").find("exactly one"), std::string::npos);
  EXPECT_NE(error_of(R"({"timestamp": NaN})").find("malformed"), std::string::npos);
  const std::string dup =
      "{" + kCamera + R"(, "sequences": [{"name": "a", "frames": []}, {"name": "a", "frames": []}]})";
  EXPECT_NE(error_of(dup).find("duplicate"), std::string::npos);
}

}  // namespace
}  // namespace scoretrack::persist
