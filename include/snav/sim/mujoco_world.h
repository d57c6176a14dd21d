// The MuJoCo world of one run, RAII over mjModel and mjData. MuJoCo never calls exit():
// each call that can raise an error runs in a guard (mujoco_error_guard.h) that turns it into
// SimError, and warnings are collected; a run reads them and ends as SimUnstable.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "snav/sim/mujoco_error_guard.h"

namespace snav::sim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Compiles MJCF text (through MuJoCo's virtual file system: no file is written). Throws
/// SimError with MuJoCo's message when it does not compile.
ModelPtr load_model_from_xml(const std::string& xml);

class MujocoWorld {
 public:
  /// One mjData over a shared, read-only model (one world per thread).
  explicit MujocoWorld(std::shared_ptr<const mjModel> model);

  const mjModel* model() const { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }

  /// Steps once; throws SimError when MuJoCo raises an error (the data is reset then).
  void step();
  /// Id of a named object, or -1.
  int id(mjtObj type, const std::string& name) const {
    return mj_name2id(model_.get(), type, name.c_str());
  }
  /// Moves door `door_<id>` into its opening (closed) or below the floor (open).
  void set_door(long door_id, bool closed, double closed_z, double open_z);

 private:
  std::shared_ptr<const mjModel> model_;
  DataPtr data_;
};

}  // namespace snav::sim
