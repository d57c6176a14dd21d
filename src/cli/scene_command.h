// `snav scene SCENE [--robot URDF] -o scene.xml`: the MJCF extrusion of a scene.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace snav::cli {

void add_scene_command(CLI::App& app, std::function<int()>& run);

}  // namespace snav::cli
