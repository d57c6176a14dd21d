#include "snav/eval/progress.h"

#include <cmath>

namespace snav::eval {
namespace {
std::string clock(double s) {
  const long t = std::lround(std::max(0.0, s));
  char b[32];
  if (t >= 3600)
    std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  else
    std::snprintf(b, sizeof b, "%ld:%02ld", t / 60, t % 60);
  return b;
}
}  // namespace

Progress::Progress(std::size_t total, std::FILE* out, bool tty)
    : total_(total), out_(out), tty_(tty), t0_(std::chrono::steady_clock::now()) {}

std::string Progress::bar(std::size_t done, std::size_t total, std::size_t failed, double elapsed_s,
                          int width) {
  const double f = total ? static_cast<double>(done) / total : 1.0;
  const int fill = static_cast<int>(std::lround(f * width));
  std::string s = "[" + std::string(fill, '#') + std::string(width - fill, '.') + "] " +
                  std::to_string(done) + "/" + std::to_string(total) + "  " +
                  std::to_string(done - failed) + " pass  " + std::to_string(failed) + " FAIL  " +
                  clock(elapsed_s) + " elapsed";
  // Time left from the mean so far: with parallel jobs the elapsed time already holds it.
  if (done > 0 && done < total) s += "  ~" + clock(elapsed_s / done * (total - done)) + " left";
  return s;
}

void Progress::finished(const std::string& id, bool pass, const std::string& failure) {
  (pass ? passed_ : failed_) += 1;
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  const std::string b = bar(passed_ + failed_, total_, failed_, t);
  if (tty_) {
    if (!pass) std::fprintf(out_, "\r\033[KFAIL %s: %s\n", id.c_str(), failure.c_str());
    std::fprintf(out_, "\r\033[K%s", b.c_str());
  } else {
    std::fprintf(out_, "%s %s %s%s%s\n", b.c_str(), pass ? "pass" : "FAIL", id.c_str(),
                 pass ? "" : ": ", failure.c_str());
  }
  std::fflush(out_);
}

void Progress::done() {
  if (tty_ && total_ > 0) std::fprintf(out_, "\n");
}

}  // namespace snav::eval
