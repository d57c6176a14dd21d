// The MuJoCo world of one run, RAII over mjModel and mjData. MuJoCo never calls exit():
// its error handler throws (SimError) and warnings are collected; a run reads them and ends
// as SimUnstable.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace snav::sim {

/// A MuJoCo error (mju_error) turned into an exception.
class SimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Installs the throwing error handler and the collecting warning handler (once per process).
void install_mujoco_handlers();
/// Warnings MuJoCo reported on this thread since the last call, then clears them.
std::vector<std::string> take_mujoco_warnings();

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
