// An output never replaces another output of the same run or one of its inputs: two flags naming the same
// file (also through a symlink, a hard link or another spelling), or an output among the files an output
// folder gets, are refused with exit code 2 on one line, before anything is read or written. A folder
// given where an input file is expected is named as such.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include "../io/test_files.hpp"
#include "cli.hpp"

namespace {

namespace fs = std::filesystem;
using scoretrack::testing::read_file;
using scoretrack::testing::run;
using scoretrack::testing::TempDir;

#define SAMPLES SCORETRACK_SOURCE_DIR "/data_samples"
#define GT " --dataroot " SAMPLES " --split val"

struct PathCase {
  const char* args;     // "@" stands for a folder holding det.json, th.json, ev/metrics_summary.json, ...
  const char* message;  // part of the one error line, "@" as in args
  int exit_code = 2;
};

void PrintTo(const PathCase& c, std::ostream* os) {
  *os << c.args;
}

std::string with_folder(std::string s, const std::string& folder) {
  for (std::size_t at = s.find('@'); at != std::string::npos; at = s.find('@', at + folder.size()))
    s.replace(at, 1, folder);
  return s;
}

// Every file under `dir` with its bytes (symlinks by their target).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const auto rel = fs::relative(e.path(), dir).string();
    if (e.is_symlink())
      out[rel] = "-> " + fs::read_symlink(e.path()).string();
    else if (e.is_regular_file())
      out[rel] = read_file(e.path());
    else
      out[rel] = "(folder)";
  }
  return out;
}

// The inputs of the cases: copies of the samples, a tracking submission, an eval folder, links.
void populate(const TempDir& dir) {
  fs::copy_file(SAMPLES "/detections.json", dir.path() / "det.json");
  fs::copy_file(SAMPLES "/camera_tracks.json", dir.path() / "th.json");
  fs::copy_file(SCORETRACK_SOURCE_DIR "/tests/tracking/data/score_model_small.json", dir.path() / "m.json");
  dir.write("ev/metrics_summary.json", read_file(SAMPLES "/camera_tracks.json"));
  dir.write("r/events_scene-0003.json", read_file(SAMPLES "/camera_tracks.json"));
  dir.write("frames.json", "{}");
  dir.write("gt.json", "{}");
  dir.write("c.json", "{\"preset\": \"cbmot-score\"}");
  dir.write("sim/detections.json", "{}");
  fs::create_symlink("det.json", dir.path() / "det_link.json");
  fs::create_hard_link(dir.path() / "det.json", dir.path() / "det_hard.json");
  fs::create_directory_symlink(dir.path(), dir.path() / "same");
  fs::create_directory(dir.path() / "folder");
}

class OutputCollision : public ::testing::TestWithParam<PathCase> {};

TEST_P(OutputCollision, IsRefusedBeforeAnyWorkAndLeavesEveryFileAsItWas) {
  TempDir dir;
  populate(dir);
  const auto before = snapshot(dir.path());
  const std::string args = with_folder(GetParam().args, dir.path().string());
  const std::string message = with_folder(GetParam().message, dir.path().string());
  const auto r = run("-q " + args);
  EXPECT_EQ(r.exit_code, GetParam().exit_code) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args << "\n" << r.output;
  EXPECT_EQ(snapshot(dir.path()), before) << args;
}

INSTANTIATE_TEST_SUITE_P(
    Cli, OutputCollision,
    ::testing::Values(
        // K1: the training pairs written over the tracks.
        PathCase{"track --detections " SAMPLES "/detections.json" GT
                 " --config cbmot-count --output @/o1.json --write-training-pairs @/o1.json",
                 "track: --write-training-pairs @/o1.json is also --output; choose another path"},
        PathCase{"track --detections " SAMPLES "/detections.json" GT
                 " --config cbmot-count --output @/o1.json --write-training-pairs @/same/./o1.json",
                 "track: --write-training-pairs @/same/./o1.json is also --output @/o1.json (the same file)"},
        // K2: an output replacing the input, by its name, a symlink or a hard link.
        PathCase{"track --detections @/det.json" GT " --config cbmot-score --output @/det.json",
                 "track: --output @/det.json is the --detections input; choose another path"},
        PathCase{"track --detections @/det.json" GT " --config cbmot-score --output @/det_link.json",
                 "track: --output @/det_link.json is the --detections input @/det.json (the same file)"},
        PathCase{"track --detections @/det.json" GT " --config cbmot-score --output @/det_hard.json",
                 "is the --detections input"},
        PathCase{"track --detections " SAMPLES "/detections.json" GT " --config @/c.json --output @/c.json",
                 "track: --output @/c.json is the --config input"},
        PathCase{"track --detections " SAMPLES "/detections.json" GT
                 " --config cbmot-score --score-update learned --score-model @/m.json --output @/m.json",
                 "track: --output @/m.json is the --score-model input"},
        PathCase{"track --detections " SAMPLES "/detections.json --frames @/frames.json --config cbmot-score "
                 "--output @/frames.json",
                 "track: --output @/frames.json is the --frames input"},
        PathCase{"track --detections " SAMPLES "/detections.json" GT
                 " --config cbmot-fusion --fuse @/th.json --output @/th.json",
                 "track: --output @/th.json is the --fuse input"},
        PathCase{"fuse --tracks @/th.json --with " SAMPLES "/camera_tracks.json" GT " --output @/th.json",
                 "fuse: --output @/th.json is the --tracks input; choose another path"},
        PathCase{"fuse --tracks " SAMPLES "/camera_tracks.json --with @/th.json" GT " --output @/th.json",
                 "fuse: --output @/th.json is the --with input"},
        // E1: --events among the files of --output-dir, and the folder's files over the input.
        PathCase{"eval --results @/th.json" GT " --output-dir @/ev --events @/ev/metrics_summary.json",
                 "eval: --events @/ev/metrics_summary.json is a file --output-dir @/ev writes "
                 "(metrics_summary.json); choose another path"},
        PathCase{"eval --results @/th.json" GT " --output-dir @/ev2 --events @/ev2/metrics_details.json",
                 "is a file --output-dir @/ev2 writes (metrics_details.json)"},
        PathCase{"eval --results @/th.json" GT " --output-dir @/ev2 --events @/ev2/metrics_per_scene.json",
                 "is a file --output-dir @/ev2 writes (metrics_per_scene.json)"},
        PathCase{"eval --results @/th.json" GT " --output-dir @/ev2 --events @/ev2",
                 "eval: --events @/ev2 is also --output-dir (a folder)"},
        PathCase{"eval --results @/th.json" GT " --output-dir @/ev2 --events @/th.json",
                 "eval: --events @/th.json is the --results input"},
        PathCase{"eval --results @/ev/metrics_summary.json" GT " --output-dir @/ev",
                 "eval: --output-dir @/ev writes metrics_summary.json over the --results input "
                 "@/ev/metrics_summary.json; choose another folder"},
        PathCase{"eval --results @/th.json" GT
                 " --output-dir @/ev2 --render-curves @/curves --events @/curves/summary.png",
                 "eval: --events @/curves/summary.png is a file --render-curves @/curves writes"},
        PathCase{"render --results @/r/events_scene-0003.json --dataroot " SAMPLES
                 " --scene scene-0003 --out @/r",
                 "render: --out @/r writes events_scene-0003.json over the --results input"},
        // X2: the association log or the report written over the map.
        PathCase{"persist --input @/frames.json --output @/map.json --log @/map.json",
                 "persist: --log @/map.json is also --output; choose another path"},
        PathCase{"persist --input @/frames.json --output @/map.json --eval @/gt.json --eval-json @/map.json",
                 "persist: --eval-json @/map.json is also --output"},
        PathCase{"persist --input @/frames.json --output @/frames.json",
                 "persist: --output @/frames.json is the --input input"},
        PathCase{"persist --input @/frames.json --eval @/gt.json --eval-json @/gt.json",
                 "persist: --eval-json @/gt.json is the --eval input"},
        PathCase{"simulate --scenes 1 --detector-model @/sim/detections.json --out @/sim",
                 "simulate: --out @/sim writes detections.json over the --detector-model input"}));

class FolderAsInputFile : public ::testing::TestWithParam<PathCase> {};

TEST_P(FolderAsInputFile, IsNamedAsAFolderOnOneLine) {
  TempDir dir;
  populate(dir);
  const std::string args = with_folder(GetParam().args, dir.path().string());
  const std::string message = with_folder(GetParam().message, dir.path().string());
  const auto r = run("-q " + args);
  EXPECT_EQ(r.exit_code, GetParam().exit_code) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args << "\n" << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "out")) << args;
}

INSTANTIATE_TEST_SUITE_P(
    Cli, FolderAsInputFile,
    ::testing::Values(
        PathCase{"eval --results @/folder" GT " --output-dir @/out",
                 "--results @/folder: is a folder, not a file"},
        PathCase{"render --results @/folder --dataroot " SAMPLES " --scene scene-0003 --out @/out",
                 "--results @/folder: is a folder, not a file"},
        PathCase{"track --detections @/folder" GT " --config cbmot-score --output @/out.json",
                 "--detections @/folder: is a folder, not a file"},
        PathCase{"track --detections " SAMPLES "/detections.json --frames @/folder --config cbmot-score "
                 "--output @/out.json",
                 "--frames @/folder: is a folder, not a file"},
        PathCase{"track --detections " SAMPLES "/detections.json" GT
                 " --config cbmot-score --score-update learned --score-model @/folder --output @/out.json",
                 "@/folder: is a folder, not a file"},
        PathCase{"track --detections " SAMPLES "/detections.json" GT " --config @/folder --output @/out.json",
                 "@/folder: is a folder, not a file, and no preset"},
        PathCase{"fuse --tracks @/folder --with " SAMPLES "/camera_tracks.json" GT " --output @/out.json",
                 "--tracks @/folder: is a folder, not a file"},
        PathCase{"fuse --tracks " SAMPLES "/camera_tracks.json --with @/folder" GT " --output @/out.json",
                 "--with @/folder: is a folder, not a file"},
        PathCase{"simulate --scenes 1 --detector-model @/folder --out @/out",
                 "--detector-model @/folder: is a folder, not a file"},
        PathCase{"persist --input @/folder --output @/out.json", "@/folder"},
        PathCase{"persist --config @/folder --input @/frames.json --output @/out.json",
                 "@/folder: is a folder, not a file, and no preset"},
        PathCase{"learn-update --pairs @/folder --out @/out.json", "@/folder: is a folder, not a file", 3}));

}  // namespace
