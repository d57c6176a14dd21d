#include "snav/sim/mujoco_world.h"

#include <cstring>

#include "snav/sim/mjcf_names.h"

namespace snav::sim {

ModelPtr load_model_from_xml(const std::string& xml) {
  install_mujoco_handlers();
  // mjVFS is a large C struct: on the heap, its files freed by mj_deleteVFS.
  struct Vfs {
    mjVFS v;
    Vfs() { mj_defaultVFS(&v); }
    ~Vfs() { mj_deleteVFS(&v); }
  };
  auto holder = std::make_unique<Vfs>();
  mjVFS* vfs = &holder->v;
  const char* name = "snav_scene.xml";
  const int size = static_cast<int>(xml.size());
  if (guarded([&] { return mj_makeEmptyFileVFS(vfs, name, size); }) != 0)
    throw SimError("MuJoCo VFS: cannot hold the scene (" + std::to_string(xml.size()) + " bytes)");
  const int i = guarded([&] { return mj_findFileVFS(vfs, name); });
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char error[1024] = {0};
  // The compiler reports into `error`; the guard catches what MuJoCo raises outside it.
  mjModel* m = guarded([&] { return mj_loadXML(name, vfs, error, sizeof error); });
  if (!m) throw SimError(std::string("MuJoCo cannot compile the scene: ") + error);
  return ModelPtr(m);
}

MujocoWorld::MujocoWorld(std::shared_ptr<const mjModel> model) : model_(std::move(model)) {
  const mjModel* m = model_.get();
  data_.reset(guarded([m] { return mj_makeData(m); }));
  if (!data_) throw SimError("MuJoCo: cannot allocate mjData");
  mjData* d = data_.get();
  guarded([m, d] { mj_forward(m, d); });
}

void MujocoWorld::step() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  try {
    guarded([m, d] { mj_step(m, d); });
  } catch (const SimError&) {
    // The step stopped midway (its stack still in use): start the data afresh.
    guarded([m, d] { mj_resetData(m, d); });
    throw;
  }
}

void MujocoWorld::set_door(long door_id, bool closed, double closed_z, double open_z) {
  const int body = id(mjOBJ_BODY, mjcf::door(door_id));
  if (body < 0) throw std::invalid_argument("no door body for doorway " + std::to_string(door_id));
  const int mocap = model_->body_mocapid[body];
  data_->mocap_pos[3 * mocap + 2] = closed ? closed_z : open_z;
}

}  // namespace snav::sim
