// libFuzzer target: scene text (any accepted shape) -> parse_scene -> GlobalMap::build, the
// path every command takes from a scene file to a map.
#include "fuzz_support.h"
#include "snav/map/global_map.h"
#include "snav/sgraph/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return snav::fuzz::accept_or_refuse(data, size, [](const std::string& text) {
    const snav::sgraph::LoadedScene s = snav::sgraph::parse_scene(text, "fuzz.yaml");
    snav::map::GlobalMap::build(s.scene);
  });
}
