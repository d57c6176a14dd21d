// `--json` for the subcommands whose jobs print progress and summaries as they go: while a
// JsonOutput lives, whatever the job writes to stdout goes to stderr, so that stdout holds
// the one JSON document print() writes.
#pragma once

#include <nlohmann/json.hpp>

namespace snav::cli {

class JsonOutput {
 public:
  /// Diverts stdout to stderr when `enabled`; otherwise does nothing.
  explicit JsonOutput(bool enabled);
  ~JsonOutput();
  JsonOutput(const JsonOutput&) = delete;
  JsonOutput& operator=(const JsonOutput&) = delete;

  bool enabled() const { return saved_ >= 0; }
  /// Restores stdout and prints `doc` on it (when enabled).
  void print(const nlohmann::json& doc);

 private:
  void restore();
  int saved_ = -1;
};

}  // namespace snav::cli
