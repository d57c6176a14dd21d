#include "building/door_room_ids.h"

#include <algorithm>
#include <limits>
#include <map>
#include <set>

namespace snav::building {
namespace {

using sgraph::Id;

// The other id of a door naming `v`, or false when it does not name `v`.
bool other_end(const DoorLink& l, Id v, Id& other) {
  if (l.r1 == v) {
    other = l.r2;
    return true;
  }
  if (l.r2 == v) {
    other = l.r1;
    return true;
  }
  return false;
}

// Narrows the far end of every door whose near end is settled, until nothing changes.
void propagate(std::vector<std::set<Id>>& cand, const std::vector<DoorLink>& links) {
  for (bool changed = true; changed;) {
    changed = false;
    for (const DoorLink& l : links) {
      for (int side = 0; side < 2; ++side) {
        const std::size_t near = side ? l.b : l.a, far = side ? l.a : l.b;
        Id other = 0;
        if (cand[near].size() != 1 || !other_end(l, *cand[near].begin(), other)) continue;
        if (cand[far].size() > 1 && cand[far].count(other)) {
          cand[far] = {other};
          changed = true;
        }
      }
    }
  }
}

}  // namespace

std::vector<Id> fresh_ids(std::size_t count, const std::set<Id>& taken) {
  const Id top = taken.empty() ? 0 : std::max<Id>(0, *taken.rbegin());
  std::vector<Id> out;
  out.reserve(count);
  if (count <= static_cast<std::size_t>(std::numeric_limits<Id>::max() - top)) {
    for (std::size_t k = 0; k < count; ++k) out.push_back(top + 1 + static_cast<Id>(k));
    return out;
  }
  for (Id v = 1; out.size() < count; ++v)
    if (!taken.count(v)) out.push_back(v);
  return out;
}

RoomIds assign_room_ids(std::size_t n, const std::vector<DoorLink>& links,
                        const std::set<Id>& named) {
  std::vector<std::map<Id, int>> votes(n);
  for (const DoorLink& l : links) {
    for (std::size_t r : {l.a, l.b}) {
      ++votes[r][l.r1];
      if (l.r2 != l.r1) ++votes[r][l.r2];
    }
  }
  std::vector<std::set<Id>> cand(n);
  for (std::size_t r = 0; r < n; ++r) {
    int most = 0;
    for (const auto& [id, count] : votes[r]) most = std::max(most, count);
    for (const auto& [id, count] : votes[r])
      if (count == most) cand[r].insert(id);
  }
  for (;;) {
    propagate(cand, links);
    auto open = std::find_if(cand.begin(), cand.end(), [](const auto& c) { return c.size() > 1; });
    if (open == cand.end()) break;
    std::set<Id> taken;
    for (const auto& c : cand)
      if (c.size() == 1) taken.insert(*c.begin());
    Id pick = *open->begin();
    for (Id id : *open)
      if (!taken.count(id)) {
        pick = id;
        break;
      }
    *open = {pick};
  }
  RoomIds out;
  out.ids.assign(n, 0);
  out.fresh.assign(n, true);
  std::map<Id, std::size_t> holder;
  for (std::size_t r = 0; r < n; ++r) {
    if (cand[r].empty()) continue;
    const Id id = *cand[r].begin();
    auto it = holder.find(id);
    if (it == holder.end()) {
      holder[id] = r;
    } else if (votes[r][id] > votes[it->second][id]) {
      it->second = r;
    }
  }
  for (const auto& [id, r] : holder) {
    out.ids[r] = id;
    out.fresh[r] = false;
  }
  const std::vector<Id> fresh = fresh_ids(
      static_cast<std::size_t>(std::count(out.fresh.begin(), out.fresh.end(), true)), named);
  std::size_t next = 0;
  for (std::size_t r = 0; r < n; ++r)
    if (out.fresh[r]) out.ids[r] = fresh[next++];
  return out;
}

}  // namespace snav::building
