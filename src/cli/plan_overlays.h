// What the renderer draws of a plan: its path, its route's rooms and its subproblem goals.
#pragma once

#include "snav/plan.h"
#include "snav_render/run_renderer.h"

namespace snav::cli {

render::RenderOverlays plan_overlays(const snav::Plan& plan);

}  // namespace snav::cli
