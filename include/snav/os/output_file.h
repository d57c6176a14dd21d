// Writes output files atomically (temporary file, then rename): a reader never sees half a
// file, and a failed run leaves the previous one in place. Outputs go to regular files and
// folders only: a path that is a device, a FIFO or a folder is refused, never replaced.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace snav::os {

/// An output path that cannot be written; the message names it and the fix. The CLI
/// reports it as bad usage (exit 2).
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& what) : std::runtime_error(what) {}
};

/// Throws OutputError when `path` exists and is not a regular file (a folder, a device, a
/// FIFO), or a file stands where one of its folders should be: an output there would replace
/// it or fail.
void check_output_file(const std::string& path);
/// Throws OutputError when two of `outputs` name one file, or an output is one of `inputs`.
void check_distinct_outputs(const std::vector<std::string>& outputs,
                            const std::vector<std::string>& inputs);
/// Throws OutputError when `dir` exists and is not a folder.
void check_output_folder(const std::string& dir);

/// Creates `dir` and its parents; throws OutputError when a part of it is a file or cannot
/// be created.
void make_folder(const std::string& dir);

/// Throws OutputError naming the path when it cannot be written (its folder cannot be made,
/// it is not a regular file, the disk is full); a failed write leaves no temporary file.
void write_file_atomic(const std::string& path, const std::string& contents);

}  // namespace snav::os
