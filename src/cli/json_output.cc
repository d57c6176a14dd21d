#include "cli/json_output.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <stdexcept>

namespace snav::cli {

JsonOutput::JsonOutput(bool enabled) {
  if (!enabled) return;
  std::cout.flush();
  std::fflush(stdout);
  saved_ = ::dup(STDOUT_FILENO);
  if (saved_ < 0 || ::dup2(STDERR_FILENO, STDOUT_FILENO) < 0)
    throw std::runtime_error("--json: the standard output could not be set aside");
}

JsonOutput::~JsonOutput() { restore(); }

void JsonOutput::restore() {
  if (saved_ < 0) return;
  std::cout.flush();
  std::fflush(stdout);
  ::dup2(saved_, STDOUT_FILENO);
  ::close(saved_);
  saved_ = -1;
}

void JsonOutput::print(const nlohmann::json& doc) {
  if (saved_ < 0) return;
  restore();
  std::cout << doc.dump(2) << "\n";
}

}  // namespace snav::cli
