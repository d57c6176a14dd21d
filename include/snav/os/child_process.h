// Starting programs without a shell: argv goes to the program as it is, so no file name
// or case id is ever parsed as a command. Looked up on PATH; a program that cannot be
// started is an error at once, not a broken pipe later.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <string>
#include <vector>

namespace snav::os {

/// A program fed through its standard input (an encoder taking frames). What it prints on
/// stdout and stderr is kept for the error message.
class ChildProcess {
 public:
  /// Starts argv[0]; throws std::runtime_error naming it when it cannot be started. The
  /// child gets SIGPIPE's default action whatever this process does with it.
  explicit ChildProcess(const std::vector<std::string>& argv);
  /// Closes its input and waits for it, when finish() was not called.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Writes all `n` bytes to its input. False when it stopped reading (it exited or closed
  /// its input): never a SIGPIPE, in any thread.
  bool write(const void* data, std::size_t n);
  /// Closes its input and waits: its exit status, 128 + N when signal N ended it.
  int finish();
  /// The last `max_bytes` of what it printed so far (complete after finish()).
  std::string output(std::size_t max_bytes = 4096) const;
  const std::string& program() const { return program_; }

 private:
  std::string program_;
  pid_t pid_ = -1;
  int in_fd_ = -1;   // our end of its stdin
  int out_fd_ = -1;  // an anonymous file holding its stdout and stderr
  int status_ = -1;
};

struct ProcessResult {
  int status = -1;     // exit status; 127 when the program could not be started
  std::string output;  // stdout and stderr together
};

/// Runs argv[0] (looked up on PATH) with no input, waits for it.
ProcessResult run_process(const std::vector<std::string>& argv);

}  // namespace snav::os
