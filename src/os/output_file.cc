#include "snav/os/output_file.h"

#include <vector>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace snav::os {

namespace fs = std::filesystem;

void check_output_file(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::exists(st) && !fs::is_regular_file(st))
    throw OutputError(path + ": is " +
                      (fs::is_directory(st) ? std::string("a folder") : "a device or FIFO") +
                      ", not a file (fix: give a file name for the output)");
  // The nearest folder on its path that exists must be a folder: a file there means the
  // output can never be made.
  for (fs::path p = fs::path(path).parent_path(); !p.empty(); p = p.parent_path()) {
    const fs::file_status ps = fs::status(p, ec);
    if (!fs::exists(ps)) {
      if (p == p.parent_path()) break;
      continue;
    }
    if (!fs::is_directory(ps))
      throw OutputError(path + ": " + p.string() +
                        " is a file, not a folder (fix: give a path in a folder you can write)");
    break;
  }
}

void check_distinct_outputs(const std::vector<std::string>& outputs,
                            const std::vector<std::string>& inputs) {
  auto same = [](const std::string& a, const std::string& b) {
    std::error_code ec;
    if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
    return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
  };
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    for (std::size_t j = i + 1; j < outputs.size(); ++j)
      if (same(outputs[i], outputs[j]))
        throw OutputError(outputs[i] + ": two outputs would be written to this one file (" +
                          outputs[j] + ") (fix: give each output a file of its own)");
    for (const std::string& in : inputs)
      if (same(outputs[i], in))
        throw OutputError(outputs[i] + ": is an input of this command too (" + in +
                          "); it would be overwritten (fix: write the output elsewhere)");
  }
}

void check_output_folder(const std::string& dir) {
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw OutputError(dir + ": is a file, not a folder (fix: give a folder for the output)");
}

void make_folder(const std::string& dir) {
  if (dir.empty()) return;
  check_output_folder(dir);
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return;
  fs::create_directories(dir, ec);
  if (ec)
    throw OutputError(dir + ": cannot create the folder: " + ec.message() +
                      " (fix: give a folder you can write)");
}

void write_file_atomic(const std::string& path, const std::string& contents) {
  const fs::path target(path);
  check_output_file(path);
  std::error_code ec;
  if (target.has_parent_path()) make_folder(target.parent_path().string());
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f)
    throw OutputError(path + ": cannot be written: " + std::strerror(errno) +
                      " (fix: give a path in a folder you can write)");
  const bool wrote = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size();
  const int write_errno = errno;
  // fclose flushes: a full disk shows here, not before.
  const bool closed = std::fclose(f) == 0;
  if (!wrote || !closed) {
    const int e = wrote ? errno : write_errno;
    std::remove(tmp.c_str());
    throw OutputError(path + ": write failed: " + std::strerror(e) +
                      " (fix: free disk space, or write elsewhere)");
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw OutputError(path + ": cannot be written: " + ec.message() +
                      " (fix: give a path in a folder you can write)");
  }
}

}  // namespace snav::os
