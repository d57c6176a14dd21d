#include "snav/sim/mujoco_world.h"

#include <cstring>
#include <mutex>

namespace snav::sim {
namespace {

thread_local std::vector<std::string> t_warnings;

void throw_error(const char* msg) { throw SimError(std::string("MuJoCo error: ") + msg); }
void keep_warning(const char* msg) { t_warnings.emplace_back(msg); }

}  // namespace

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throw_error;
    mju_user_warning = keep_warning;
  });
}

std::vector<std::string> take_mujoco_warnings() {
  std::vector<std::string> out;
  out.swap(t_warnings);
  return out;
}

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
  if (mj_makeEmptyFileVFS(vfs, name, static_cast<int>(xml.size())) != 0)
    throw SimError("MuJoCo VFS: cannot hold the scene (" + std::to_string(xml.size()) + " bytes)");
  const int i = mj_findFileVFS(vfs, name);
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char error[1024] = {0};
  mjModel* m = mj_loadXML(name, vfs, error, sizeof error);
  if (!m) throw SimError(std::string("MuJoCo cannot compile the scene: ") + error);
  return ModelPtr(m);
}

MujocoWorld::MujocoWorld(std::shared_ptr<const mjModel> model) : model_(std::move(model)) {
  install_mujoco_handlers();
  data_.reset(mj_makeData(model_.get()));
  if (!data_) throw SimError("MuJoCo: cannot allocate mjData");
  mj_forward(model_.get(), data_.get());
}

void MujocoWorld::step() {
  try {
    mj_step(model_.get(), data_.get());
  } catch (const SimError&) {
    mj_resetData(model_.get(), data_.get());
    throw;
  }
}

void MujocoWorld::set_door(long door_id, bool closed, double closed_z, double open_z) {
  const int body = id(mjOBJ_BODY, "door_" + std::to_string(door_id));
  if (body < 0) throw std::invalid_argument("no door body for doorway " + std::to_string(door_id));
  const int mocap = model_->body_mocapid[body];
  data_->mocap_pos[3 * mocap + 2] = closed ? closed_z : open_z;
}

}  // namespace snav::sim
