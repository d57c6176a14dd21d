#include "eval/result_store.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace snav::eval {

std::map<std::string, nlohmann::json> read_results(const std::string& path, std::size_t* skipped) {
  std::map<std::string, nlohmann::json> out;
  std::ifstream in(path);
  std::string line;
  std::size_t bad = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("case") || !j["case"].is_string()) {
      ++bad;
      continue;
    }
    const std::string id = j["case"].get<std::string>();
    out[id] = std::move(j);
  }
  if (skipped) *skipped = bad;
  return out;
}

ResultAppender::ResultAppender(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot append to " + path + ": " + std::strerror(errno));
}

ResultAppender::~ResultAppender() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultAppender::append(const nlohmann::json& j) {
  const std::string line = j.dump() + "\n";
  // One write of the whole line: O_APPEND makes it land at the end in one piece.
  const ssize_t n = ::write(fd_, line.data(), line.size());
  if (n != static_cast<ssize_t>(line.size()))
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
  if (::fsync(fd_) != 0)
    throw std::runtime_error("cannot sync " + path_ + ": " + std::strerror(errno));
}

}  // namespace snav::eval
