#pragma once
// Files of a side output (plots a script draws, an events file it reads) prepared in a hidden folder
// beside their destination, and moved into it only when all of them are complete: a run that fails half
// way leaves nothing under the final names.
#include <filesystem>

#include "scoretrack/io/temp_file_registry.hpp"

namespace scoretrack::io {

class StagingDirectory {
 public:
  // A fresh folder `.scoretrack-staging-XXXXXX` in the nearest existing ancestor of `destination` (so
  // that publish() renames within one filesystem). Throws Error naming `destination` when it cannot be
  // created.
  explicit StagingDirectory(const std::filesystem::path& destination);
  StagingDirectory(const StagingDirectory&) = delete;
  StagingDirectory& operator=(const StagingDirectory&) = delete;
  // Removes the folder and whatever is still in it.
  ~StagingDirectory();

  const std::filesystem::path& path() const { return path_; }
  // Creates `destination` (and its parents) and renames every regular file of the staging folder into it,
  // replacing files of the same names. Throws Error naming the file that could not be moved.
  void publish();

 private:
  std::filesystem::path destination_;
  std::filesystem::path path_;
  TempFileRegistration registration_;  // removed by the CLI's forced exit on a signal too
};

}  // namespace scoretrack::io
