// libFuzzer target: regression-suite text, resolved against scenes/suites/ so that the
// bundled scenes and robots are reachable (random pairs and door events are expanded).
// Every input's cost is bounded, so that a run passes or fails the same way on a busy
// machine: each scene's map is built once for the whole run, with a coarse SDF (random
// pairs use exact wall distances, not the SDF), and a suite may expand to 50 cases (a
// random pair can take 20,000 rejection draws).
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "fuzz_support.h"
#include "snav/eval/suite.h"
#include "snav/map/global_map.h"
#include "snav/sgraph/scene_loader.h"

namespace {

std::shared_ptr<const snav::map::GlobalMap> map_of(const std::string& scene) {
  // By the file, however the input spells its path; a scene refused is refused again
  // without being read again.
  struct Built {
    std::shared_ptr<const snav::map::GlobalMap> map;
    std::exception_ptr refusal;
  };
  static std::map<std::string, Built> built;
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(scene, ec);
  Built& b = built[ec ? scene : canonical.string()];
  if (!b.map && !b.refusal) {
    try {
      snav::map::MapSettings settings;
      settings.sdf_resolution = 0.25;
      b.map = std::make_shared<const snav::map::GlobalMap>(
          snav::map::GlobalMap::build(snav::sgraph::load_scene(scene).scene, settings));
    } catch (...) {
      b.refusal = std::current_exception();
    }
  }
  if (b.refusal) std::rethrow_exception(b.refusal);
  return b.map;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return snav::fuzz::accept_or_refuse(data, size, [](const std::string& text) {
    snav::eval::SuiteOptions options;
    options.max_cases = 50;
    options.map_of = map_of;
    snav::eval::parse_suite(text, SNAV_FUZZ_SUITE_DIR "/fuzz.yaml", options);
  });
}
