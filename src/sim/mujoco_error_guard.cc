#include "snav/sim/mujoco_error_guard.h"

#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace snav::sim {
namespace {
thread_local std::vector<std::string> t_warnings;
}  // namespace

extern "C" {

/// Installed as mju_user_error: never returns and never throws.
static void snav_sim_mujoco_error(const char* msg) noexcept {
  mujoco_guard_detail::ThreadState& st = mujoco_guard_detail::t_state;
  std::snprintf(st.message, sizeof st.message, "%s", msg ? msg : "(no message)");
  if (st.guard) std::longjmp(*st.guard, 1);
  // An error outside every guard: MuJoCo's state is broken past this point and there is no
  // C++ frame to report it to, so the process ends here rather than compute on garbage.
  std::fprintf(stderr, "MuJoCo error outside a guarded call: %s\n", st.message);
  std::fflush(stderr);
  std::abort();
}

/// Installed as mju_user_warning: keeps the warning for take_mujoco_warnings().
static void snav_sim_mujoco_warning(const char* msg) noexcept {
  try {
    t_warnings.emplace_back(msg ? msg : "");
  } catch (...) {
    // Out of memory: the warning is lost, but nothing may unwind into MuJoCo.
  }
}

}  // extern "C"

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = snav_sim_mujoco_error;
    mju_user_warning = snav_sim_mujoco_warning;
  });
}

std::vector<std::string> take_mujoco_warnings() {
  std::vector<std::string> out;
  out.swap(t_warnings);
  return out;
}

}  // namespace snav::sim
