// libFuzzer target: regression-suite text, resolved against scenes/suites/ so that the
// bundled scenes and robots are reachable (random pairs and door events are expanded).
#include "snav/eval/suite.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return snav::fuzz::accept_or_refuse(data, size, [](const std::string& text) {
    snav::eval::parse_suite(text, SNAV_FUZZ_SUITE_DIR "/fuzz.yaml");
  });
}
