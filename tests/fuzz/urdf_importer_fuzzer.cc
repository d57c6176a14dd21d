// libFuzzer target: URDF text -> urdfdom -> the diff-drive robot model -> the robot in an
// MJCF scene compiled by MuJoCo. A URDF the importer accepts must compile: a MuJoCo error
// (SimError) after acceptance escapes and counts as a finding.
#include "fuzz_support.h"
#include "snav/map/global_map.h"
#include "snav/sgraph/scene_loader.h"
#include "snav/sim/mjcf_builder.h"
#include "snav/sim/mujoco_world.h"
#include "snav/sim/urdf_importer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const snav::map::GlobalMap map = snav::map::GlobalMap::build(
      snav::sgraph::load_scene(SNAV_FUZZ_SCENE_DIR "/snav_paper.yaml").scene);
  snav::sim::install_mujoco_handlers();
  return snav::fuzz::accept_or_refuse(data, size, [](const std::string& text) {
    const snav::sim::RobotModel robot = snav::sim::import_urdf_text(text, "fuzz.urdf");
    const std::string xml =
        snav::sim::build_mjcf(map, {}, snav::sim::RobotPlacement{&robot, 3.0, 3.0, 0.0});
    snav::sim::load_model_from_xml(xml);
  });
}
