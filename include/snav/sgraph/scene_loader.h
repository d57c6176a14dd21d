// Loads a scene from any of the accepted shapes (docs/scene-format.md):
// RoomsData-shaped YAML/JSON with doorways, a raw `ros2 topic echo` dump (unknown fields,
// `---` streams), or a situational_graphs_reasoning_msgs/Graph dump.
#pragma once

#include <string>
#include <vector>

#include "snav/sgraph/scene.h"

namespace snav::sgraph {

struct LoadedScene {
  Scene scene;
  std::vector<std::string> warnings;  // things accepted but worth telling the user
};

/// Loads `path`; doorways come from `doorways_path` when given (a file with a `doorways:`
/// list, itself possibly a `---` stream), else from `path`. Throws SceneError; a refused
/// scene returns nothing.
LoadedScene load_scene(const std::string& path, const std::string& doorways_path = {});

/// Parses scene text already in memory; `name` stands for the file in messages.
LoadedScene parse_scene(const std::string& text, const std::string& name);

}  // namespace snav::sgraph
