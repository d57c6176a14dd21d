// What reading one input costs, for /usr/bin/time -v to measure: a scene loaded
// (sgraph::load_scene: the YAML parse and the field checks, no map built) or a path file
// read (planner::load_path_file). benchmarks/load_cost.sh runs it on inputs of 1x to 8x size.
//   snav_bench_input_cost scene FILE | path FILE
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "snav/planner/path_file.h"
#include "snav/sgraph/scene_loader.h"

int main(int argc, char** argv) {
  if (argc != 3 || (std::strcmp(argv[1], "scene") != 0 && std::strcmp(argv[1], "path") != 0)) {
    std::fprintf(stderr, "usage: snav_bench_input_cost scene|path FILE\n");
    return 2;
  }
  try {
    if (std::strcmp(argv[1], "scene") == 0) {
      const snav::sgraph::LoadedScene s = snav::sgraph::load_scene(argv[2]);
      std::size_t corners = 0;
      for (const snav::sgraph::Room& r : s.scene.rooms) corners += r.contour.size();
      std::printf("%zu rooms, %zu corners\n", s.scene.rooms.size(), corners);
    } else {
      const snav::planner::PathFile p = snav::planner::load_path_file(argv[2]);
      std::printf("%zu waypoints (%s)\n", p.points.size(), p.format.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
