// What a fuzz target may do with hostile input: accept it, or refuse it the way the CLI
// does (SceneError or std::invalid_argument, exit 2). Any other exception escapes and
// libFuzzer reports it as a crash, as it does every sanitizer finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "snav/sgraph/scene_error.h"

namespace snav::fuzz {

/// Runs `f` on the input as text; a clean refusal is an answer, not a finding.
template <typename F>
int accept_or_refuse(const std::uint8_t* data, std::size_t size, F&& f) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    f(text);
  } catch (const sgraph::SceneError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}

}  // namespace snav::fuzz
