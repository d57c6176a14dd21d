// What the renderer draws of a plan: its path, its route's rooms and its subproblem goals.
#pragma once

#include "snav/planner/plan.h"
#include "snav/render/run_renderer.h"

namespace snav::harness {

render::RenderOverlays plan_overlays(const planner::Plan& plan);

}  // namespace snav::harness
