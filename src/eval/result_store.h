// A campaign's results file: JSON lines, one whole line per finished case, appended with
// one write() and an fsync, so that a kill at any moment loses no finished case and leaves
// at most one cut-off last line, which readers skip.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace snav::eval {

/// The whole lines of `path` by their "case" (a missing file reads as empty); `skipped`,
/// when given, counts the lines that were not whole JSON objects with a case.
std::map<std::string, nlohmann::json> read_results(const std::string& path,
                                                   std::size_t* skipped = nullptr);

/// Appends result lines to a file (created when missing), each durable once append returns.
class ResultAppender {
 public:
  explicit ResultAppender(const std::string& path);
  ~ResultAppender();
  ResultAppender(const ResultAppender&) = delete;
  ResultAppender& operator=(const ResultAppender&) = delete;

  /// Writes `j` as one line and syncs it to disk; throws std::runtime_error on failure.
  void append(const nlohmann::json& j);

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace snav::eval
