// Runs a program (no shell, so no quoting) and collects what it printed.
#pragma once

#include <string>
#include <vector>

namespace snav::cli {

struct ProcessResult {
  int status = -1;     // exit status; 127 when the program could not be started
  std::string output;  // stdout and stderr together
};

/// Runs argv[0] (looked up on PATH) with the arguments, waits for it.
ProcessResult run_process(const std::vector<std::string>& argv);

}  // namespace snav::cli
