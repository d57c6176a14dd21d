#include "snav/os/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <utility>

namespace snav::os {

namespace {

std::string mib(std::size_t bytes) {
  return std::to_string((bytes + (std::size_t{1} << 20) - 1) >> 20) + " MiB";
}

// Closes the descriptor on every path out.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

// The live InputRecord's files, by (device, inode): the path each was first read under.
struct ReadLog {
  std::mutex mu;
  int depth = 0;
  std::map<std::pair<dev_t, ino_t>, std::string> files;
};
ReadLog& read_log() {
  static ReadLog log;
  return log;
}

void remember(const struct stat& st, const std::string& path) {
  ReadLog& log = read_log();
  std::lock_guard<std::mutex> lock(log.mu);
  if (log.depth > 0) log.files.emplace(std::make_pair(st.st_dev, st.st_ino), path);
}

}  // namespace

InputRecord::InputRecord() {
  ReadLog& log = read_log();
  std::lock_guard<std::mutex> lock(log.mu);
  ++log.depth;
}

InputRecord::~InputRecord() {
  ReadLog& log = read_log();
  std::lock_guard<std::mutex> lock(log.mu);
  if (--log.depth == 0) log.files.clear();
}

void note_input(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) remember(st, path);
}

std::optional<std::string> input_read_as(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  ReadLog& log = read_log();
  std::lock_guard<std::mutex> lock(log.mu);
  const auto it = log.files.find({st.st_dev, st.st_ino});
  if (it == log.files.end()) return std::nullopt;
  return it->second;
}

std::size_t input_limit() {
  const char* env = std::getenv("SNAV_MAX_INPUT_MB");
  if (!env || !*env) return kDefaultInputLimit;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(env, &end, 10);
  if (errno != 0 || *end != '\0' || v < 1 || v > 65536)
    throw InputFileError("",
                         std::string("SNAV_MAX_INPUT_MB = '") + env +
                             "': must be a whole number of MiB in [1, 65536] (fix: set it so, or "
                             "unset it for the default of 16)");
  return static_cast<std::size_t>(v) << 20;
}

std::string read_input_file(const std::string& path, const std::string& what, std::size_t limit) {
  // A C file API stops at a NUL: "a.yaml\0junk" would open a.yaml.
  if (path.find('\0') != std::string::npos)
    throw InputFileError(path.substr(0, path.find('\0')),
                         "the file name holds a NUL character (fix: give the name without it)");
  // O_NONBLOCK: opening a FIFO must not wait for a writer; the fstat below refuses it.
  Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY)};
  if (f.fd < 0) {
    const int e = errno;
    if (e == ENOENT)
      throw InputFileError(path, "cannot open the file: no such file (fix: check the path)");
    throw InputFileError(path, std::string("cannot open the file: ") + std::strerror(e) +
                                   " (fix: check the path and its permissions)");
  }
  struct stat st {};
  if (::fstat(f.fd, &st) != 0)
    throw InputFileError(path, std::string("cannot read the file: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) {
    const char* kind = S_ISDIR(st.st_mode)    ? "a folder"
                       : S_ISFIFO(st.st_mode) ? "a FIFO"
                       : S_ISCHR(st.st_mode)  ? "a character device"
                       : S_ISBLK(st.st_mode)  ? "a block device"
                       : S_ISSOCK(st.st_mode) ? "a socket"
                                              : "not a regular file";
    throw InputFileError(path, std::string("is ") + kind + ", not a regular file (fix: give the " +
                                   what + " as a regular file)");
  }
  if (static_cast<unsigned long long>(st.st_size) > limit)
    throw InputFileError(
        path, "the file is " + mib(st.st_size) + ", above the input limit of " + mib(limit) +
                  " for a " + what +
                  " (fix: check it is the right file, or raise SNAV_MAX_INPUT_MB)");
  remember(st, path);
  std::string text;
  text.resize(static_cast<std::size_t>(st.st_size));
  std::size_t got = 0;
  // Read until EOF, allowing for a file that grows; never beyond the limit.
  for (;;) {
    if (got == text.size()) {
      if (text.size() >= limit + 1) break;
      text.resize(std::min(limit + 1, std::max<std::size_t>(text.size() * 2, 4096)));
    }
    const ssize_t n = ::read(f.fd, text.data() + got, text.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputFileError(path, std::string("cannot read the file: ") + std::strerror(errno));
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  if (got > limit)
    throw InputFileError(path, "the file grew above the input limit of " + mib(limit) +
                                   " while it was read (fix: give a file that is not "
                                   "being written)");
  text.resize(got);
  return text;
}

}  // namespace snav::os
