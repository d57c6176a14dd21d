// The boundary between MuJoCo's C code and ours. MuJoCo reports errors by calling
// mju_user_error; a C++ exception thrown from there would unwind MuJoCo's C frames, which is
// undefined behaviour, and a handler that returns lets MuJoCo carry on past the error. So
// the handler copies the message and longjmps to the innermost guard of its own thread,
// and the guard throws SimError in C++ (the pattern of MuJoCo's Python bindings).
#pragma once

#include <mujoco/mujoco.h>

#include <csetjmp>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace snav::sim {

/// A MuJoCo error (mju_error) turned into an exception.
class SimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace mujoco_guard_detail {

struct ThreadState {
  std::jmp_buf* guard = nullptr;  // the innermost guard of this thread; null: none
  char message[1024] = {};        // MuJoCo's last error on this thread
};
inline thread_local ThreadState t_state;

}  // namespace mujoco_guard_detail

/// Installs the error handler (which copies the message and longjmps to this thread's
/// innermost guard; outside every guard it aborts with the message, since MuJoCo's state is
/// broken past that point) and the warning handler (which keeps the warning for
/// take_mujoco_warnings()). Once per process; every guard does it.
void install_mujoco_handlers();

/// Warnings MuJoCo reported on this thread since the last call, then clears them.
std::vector<std::string> take_mujoco_warnings();

namespace mujoco_guard_detail {

// longjmp skips destructors: between setjmp and MuJoCo only trivially destructible state
// lives here, and `f` (the caller's lambda) must hold none either.
template <class F>
void run_guarded(F& f) {
  install_mujoco_handlers();
  std::jmp_buf* const outer = t_state.guard;
  std::jmp_buf here;
  if (setjmp(here) == 0) {
    t_state.guard = &here;
    try {
      f();
    } catch (...) {
      t_state.guard = outer;
      throw;
    }
    t_state.guard = outer;
    return;
  }
  // Landed from the handler: MuJoCo's frames are gone, this frame is C++ again.
  t_state.guard = outer;
  throw SimError(std::string("MuJoCo error: ") + t_state.message);
}

}  // namespace mujoco_guard_detail

/// Runs `f`, a few MuJoCo calls, and returns what it returns (a trivially destructible
/// value); a MuJoCo error inside throws SimError("MuJoCo error: <message>") on this thread.
/// `f` must create no object with a non-trivial destructor (no std::string, no vector):
/// MuJoCo's error jumps out of it without running them. Guards nest.
template <class F>
auto guarded(F&& f) -> decltype(f()) {
  using R = decltype(f());
  if constexpr (std::is_void_v<R>) {
    mujoco_guard_detail::run_guarded(f);
  } else {
    static_assert(std::is_trivially_destructible_v<R> && std::is_trivially_copyable_v<R>,
                  "guarded() returns plain values only");
    R out{};
    auto call = [&] { out = f(); };
    mujoco_guard_detail::run_guarded(call);
    return out;
  }
}

}  // namespace snav::sim
