// Writes an output file atomically (temporary file, then rename): a reader never sees half
// a file, and a failed run leaves the previous one in place.
#pragma once

#include <string>

namespace snav::cli {

/// Throws std::runtime_error naming the path when it cannot be written.
void write_file_atomic(const std::string& path, const std::string& contents);

}  // namespace snav::cli
