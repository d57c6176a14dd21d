#include "snav/sgraph/scene.h"

#include <algorithm>

namespace snav::sgraph {

std::string Room::label() const { return name.empty() ? "room " + std::to_string(id) : name; }

namespace {
template <typename T, typename Pred>
const T* find_if_ptr(const std::vector<T>& v, Pred pred) {
  auto it = std::find_if(v.begin(), v.end(), pred);
  return it == v.end() ? nullptr : &*it;
}
}  // namespace

const Room* Scene::find_room(Id id) const {
  return find_if_ptr(rooms, [id](const Room& r) { return r.id == id; });
}

const Room* Scene::find_room_by_name(const std::string& name) const {
  return find_if_ptr(rooms, [&name](const Room& r) { return r.name == name; });
}

const Doorway* Scene::find_doorway(Id id) const {
  return find_if_ptr(doorways, [id](const Doorway& d) { return d.id == id; });
}

}  // namespace snav::sgraph
