// The scenes and robots the sim tests share, loaded once per test binary.
#pragma once

#include <string>

#include "snav/map/global_map.h"
#include "snav/sgraph/scene_loader.h"
#include "snav/sim/robot_model.h"
#include "snav/sim/urdf_importer.h"
#include "test_support.h"

namespace snav::sim::test_scenes {

inline const map::GlobalMap& paper() {
  static const map::GlobalMap m = map::GlobalMap::build(
      sgraph::load_scene(test::source_dir() + "/scenes/snav_paper.yaml").scene);
  return m;
}

/// The bundled flat of rooms given by their outlines (an L with a column, a slanted wall).
inline const map::GlobalMap& outline_flat() {
  static const map::GlobalMap m = map::GlobalMap::build(
      sgraph::load_scene(test::source_dir() + "/scenes/outline_flat.yaml").scene);
  return m;
}

/// A bundled robot, by its path under models/.
inline RobotModel robot(const std::string& file) {
  return import_urdf(test::source_dir() + "/models/" + file);
}

}  // namespace snav::sim::test_scenes
