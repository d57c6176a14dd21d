// Progress of a long campaign on stderr: counts of passed and failed, elapsed time and an
// estimate of the time left. On a terminal one line is redrawn in place; in a log (CI)
// every finished case gets its own line.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace snav::eval {

class Progress {
 public:
  /// `total` cases will be reported to `out`; `tty` selects the redrawn bar.
  Progress(std::size_t total, std::FILE* out, bool tty);

  /// One case finished (not thread-safe: call under the caller's lock).
  void finished(const std::string& id, bool pass, const std::string& failure);
  /// Ends the bar's line.
  void done();

  /// "[#####.....] 12/30  11 pass  1 FAIL  0:32 elapsed  ~0:48 left" (for tests, too).
  static std::string bar(std::size_t done, std::size_t total, std::size_t failed, double elapsed_s,
                         int width = 24);

 private:
  std::size_t total_, passed_ = 0, failed_ = 0;
  std::FILE* out_;
  bool tty_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace snav::eval
