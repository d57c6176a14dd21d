// A plug point for whatever watches a run (the renderer): it sees the world after each
// control step and may not change it. Rendering never changes the simulation.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "snav/map/geometry.h"
#include "snav/sim/regulation_functions.h"

namespace snav::sim {

struct ContactEvent;

struct RunFrame {
  double time = 0;
  Pose2 pose;
  double speed = 0;           // commanded forward speed, m/s
  double measured_speed = 0;  // measured forward speed (smoothed over 0.3 s), m/s
  double slip = 0;            // share of the wheels' rolling that did not move the robot
  const char* status = "";
  const std::vector<Pose2>* trajectory = nullptr;
  const std::vector<ContactEvent>* contacts = nullptr;
  const std::vector<map::Point>* path = nullptr;  // tracked now (a replan replaces the first)
  double footprint_radius = 0;                    // the robot's, m (the top view's marker)
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  /// After each control step. `data` is the run's own: read it, do not write it.
  virtual void on_step(const mjModel* model, mjData* data, const RunFrame& frame) = 0;
  /// Once, when the run has ended (with its final status).
  virtual void on_end(const mjModel* model, mjData* data, const RunFrame& frame) = 0;
};

}  // namespace snav::sim
