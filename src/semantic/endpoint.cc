#include "snav/semantic/endpoint.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace snav::semantic {

namespace {
bool parse_point(const std::string& t, double& x, double& y) {
  char tail = 0;
  return std::sscanf(t.c_str(), " %lf , %lf %c", &x, &y, &tail) == 2 && std::isfinite(x) &&
         std::isfinite(y);
}
bool parse_id(const std::string& t, sgraph::Id& id) {
  char tail = 0;
  long long v = 0;
  if (std::sscanf(t.c_str(), " %lld %c", &v, &tail) != 1) return false;
  id = v;
  return true;
}
}  // namespace

Endpoint resolve_endpoint(const std::string& text, const map::GlobalMap& map) {
  Endpoint e;
  e.text = text;
  double x = 0, y = 0;
  sgraph::Id id = 0;
  if (parse_point(text, x, y)) {
    e.point = map::Point(x, y);
    const auto room = map.room_at(e.point);
    if (!room) {
      std::string where = "outside every room";
      if (const auto d = map.doorway_at(e.point))
        where = "in doorway " + std::to_string(*d) + ", not in a room";
      throw std::invalid_argument("point '" + text + "' is " + where +
                                  ": give a point inside a room, a room id or a name");
    }
    e.room = *room;
    return e;
  }
  const map::RoomContour* r = nullptr;
  if (parse_id(text, id)) r = map.room(id);
  if (!r)
    for (const map::RoomContour& c : map.rooms())
      if (c.name == text) r = &c;
  if (!r)
    throw std::invalid_argument("'" + text +
                                "' is neither a point x,y, a room id nor a room name of this map");
  e.room = r->id;
  e.point = r->center;
  return e;
}

std::string format_point(const map::Point& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f,%.3f", p.x(), p.y());
  return buf;
}

}  // namespace snav::semantic
