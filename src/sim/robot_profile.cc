#include "snav/sim/robot_profile.h"

#include <filesystem>
#include <system_error>

#include "snav/sgraph/scene_error.h"
#include "snav/sgraph/yaml_document.h"

namespace snav::sim {

std::string profile_path(const std::string& urdf) {
  const std::string ext = ".urdf";
  if (urdf.size() > ext.size() && urdf.compare(urdf.size() - ext.size(), ext.size(), ext) == 0)
    return urdf.substr(0, urdf.size() - ext.size()) + ".profile.yaml";
  return urdf + ".profile.yaml";
}

RobotProfile load_robot_profile(const std::string& urdf) {
  RobotProfile p;
  const std::string file = profile_path(urdf);
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return p;
  const sgraph::YamlDocument doc = sgraph::read_last_document(file);
  const std::string tag = "robot profile";
  if (!doc.root.IsMap())
    throw sgraph::SceneError(doc.where(doc.root), tag, "is not a map of limits",
                             "write `max_speed: 0.22` and the like, one per line");
  sgraph::check_keys(doc, doc.root, tag,
                     {"max_speed", "max_turn_rate", "max_accel", "max_turn_accel"});
  p.source = file;
  const auto limit = [&](const char* key, double hi, const char* unit) {
    if (!doc.root[key]) return 0.0;
    const double v = sgraph::read_number(doc, doc.root, key, tag);
    if (!(v > 0 && v <= hi))
      throw sgraph::SceneError(doc.where(doc.root[key]), tag,
                               std::string("`") + key + "` must be in (0, " +
                                   std::to_string(static_cast<int>(hi)) + "] " + unit,
                               "give the maker's published limit, or leave the key out");
    return v;
  };
  p.max_speed = limit("max_speed", 10, "m/s");
  p.max_turn_rate = limit("max_turn_rate", 20, "rad/s");
  p.max_accel = limit("max_accel", 20, "m/s^2");
  p.max_turn_accel = limit("max_turn_accel", 50, "rad/s^2");
  return p;
}

}  // namespace snav::sim
