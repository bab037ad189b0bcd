#pragma once
// Small input files (configs, score models, frame lists, training pairs, persist inputs) read whole, with
// one-line errors naming the file: a folder is "PATH: is a folder, not a file", not a stream's message.
#include <filesystem>
#include <string>

namespace scoretrack {

// Which error a file that cannot be read is: bad input data (InputError, exit 3) or bad parameters
// (ConfigError, exit 2: configs and models).
enum class InputFileKind { data, config };

// Throws the error of `kind` when `path` is missing, a folder, or cannot be opened or read.
std::string read_input_file(const std::filesystem::path& path, InputFileKind kind = InputFileKind::data);

// Why `path`, opened as `fd`, is no file to read ("is a folder, not a file"), or "" for a file.
std::string not_a_file_reason(int fd);

}  // namespace scoretrack
