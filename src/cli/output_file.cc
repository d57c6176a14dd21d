#include "cli/output_file.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace snav::cli {

void write_file_atomic(const std::string& path, const std::string& contents) {
  const std::filesystem::path target(path);
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + path + ": the folder is not writable");
    out << contents;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + path + ": write failed (disk full?)");
  }
  std::filesystem::rename(tmp, target);
}

}  // namespace snav::cli
