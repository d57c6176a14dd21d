// Imports the S-Graphs scene graph as `ros2 topic echo` prints
// situational_graphs_reasoning_msgs/Graph: Plane, Finite Room and Doorway nodes joined by edges.
#pragma once

#include "snav/sgraph/scene_loader.h"
#include "snav/sgraph/yaml_document.h"

namespace snav::sgraph {

/// Builds a Scene from a Graph document. Planes are sorted into x/y by their largest normal
/// component; a doorway's width is its `width` attribute, else the default door width.
/// Node types other than the three are skipped with a warning. Throws SceneError.
LoadedScene import_graph_dump(const YamlDocument& doc);

}  // namespace snav::sgraph
