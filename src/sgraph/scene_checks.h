// Field checks that need no geometry: ids unique, doorways naming two distinct existing
// rooms, positive widths, enough planes, non-degenerate normals.
#pragma once

#include "snav/sgraph/scene.h"

namespace snav::sgraph {

/// Throws SceneError at the first element that breaks a rule.
void check_scene_fields(const Scene& scene);

}  // namespace snav::sgraph
