// MuJoCo's errors cross into C++ through the guard: as SimError on the thread that raised
// them, leaving every other thread's simulation alone.
#include "snav/sim/mujoco_error_guard.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "snav/sim/mujoco_world.h"

namespace snav::sim {
namespace {

// A box dropped onto a plane: contacts and the constraint solver in every step.
constexpr char kBoxOnPlane[] = R"(<mujoco>
  <worldbody>
    <geom type="plane" size="5 5 0.1"/>
    <body pos="0 0 0.5"><freejoint/><geom type="box" size="0.1 0.1 0.1" mass="1"/></body>
  </worldbody>
</mujoco>)";

std::shared_ptr<const mjModel> box_model() {
  return std::shared_ptr<const mjModel>(load_model_from_xml(kBoxOnPlane).release(), ModelDeleter());
}

// The box's height after `n` steps of `world`.
double drop(MujocoWorld& world, int n) {
  for (int k = 0; k < n; ++k) world.step();
  return world.data()->qpos[2];
}

// A ray of zero length: MuJoCo's mj_ray refuses it with mju_error.
double zero_ray(const MujocoWorld& world) {
  const mjtNum origin[3] = {0, 0, 1}, dir[3] = {0, 0, 0};
  int geom = -1;
  return guarded(
      [&] { return mj_ray(world.model(), world.data(), origin, dir, nullptr, 1, -1, &geom); });
}

// What guarded(f) threw, or "" when it threw nothing.
template <class F>
std::string error_of(F&& f) {
  try {
    guarded(f);
  } catch (const SimError& e) {
    return e.what();
  }
  return "";
}

const std::string kZeroRayError = "MuJoCo error: mj_ray: vector length is too small";

TEST(MujocoErrorGuard, AnErrorInsideIsASimErrorWithMujocosMessage) {
  EXPECT_EQ(error_of([] { mju_error("raised on purpose"); }), "MuJoCo error: raised on purpose");
  MujocoWorld world(box_model());
  try {
    zero_ray(world);
    ADD_FAILURE() << "mj_ray took a zero vector";
  } catch (const SimError& e) {
    EXPECT_EQ(e.what(), kZeroRayError);
  }
  // And the same call, well formed, returns MuJoCo's answer: the plane, 1 m below.
  const mjtNum origin[3] = {1, 1, 1}, down[3] = {0, 0, -1};
  int geom = -1;
  const mjtNum r = guarded(
      [&] { return mj_ray(world.model(), world.data(), origin, down, nullptr, 1, -1, &geom); });
  EXPECT_NEAR(r, 1.0, 1e-9);
  EXPECT_EQ(geom, 0);
}

TEST(MujocoErrorGuard, AnEmptySceneIsASimErrorNotAnAbort) {
  // MuJoCo's virtual file system refuses a file of 0 bytes with mju_error.
  try {
    load_model_from_xml("");
    ADD_FAILURE() << "an empty scene loaded";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("positive filesize"), std::string::npos) << e.what();
  }
}

TEST(MujocoErrorGuard, AFailedStepIsASimErrorAndTheWorldStepsOnAfterIt) {
  MujocoWorld world(box_model());
  drop(world, 10);
  world.data()->pstack = world.data()->nstack;  // no room left on MuJoCo's stack
  try {
    world.step();
    ADD_FAILURE() << "mj_step ran with a full stack";
  } catch (const SimError& e) {
    EXPECT_EQ(std::string(e.what()), "MuJoCo error: Stack overflow");
  }
  EXPECT_EQ(world.data()->pstack, 0);  // the data were reset
  EXPECT_EQ(world.data()->time, 0.0);
  MujocoWorld fresh(box_model());
  EXPECT_EQ(drop(world, 500), drop(fresh, 500));  // as if the error had never been
  EXPECT_NEAR(world.data()->qpos[2], 0.1, 0.01);  // at rest on the plane
}

TEST(MujocoErrorGuard, GuardsNestAndUnwind) {
  // An inner error caught inside an outer guard: the outer guard is the active one again.
  int caught = 0;
  EXPECT_EQ(error_of([&] {
              try {
                guarded([] { mju_error("inner"); });
              } catch (const SimError&) {
                ++caught;
              }
              mju_error("outer");
            }),
            "MuJoCo error: outer");
  EXPECT_EQ(caught, 1);
  // An inner error left to the outer guard passes through it.
  EXPECT_EQ(error_of([] { guarded([] { mju_error("through"); }); }), "MuJoCo error: through");
  // A C++ exception from inside unwinds the guard too.
  EXPECT_THROW(guarded([] { throw std::runtime_error("not MuJoCo"); }), std::runtime_error);
  EXPECT_EQ(mujoco_guard_detail::t_state.guard, nullptr);
  // And later calls, failing or not, behave as the first.
  MujocoWorld world(box_model());
  EXPECT_EQ(error_of([&] { zero_ray(world); }), kZeroRayError);
  EXPECT_EQ(error_of([&] { zero_ray(world); }), kZeroRayError);
  EXPECT_NO_THROW(drop(world, 100));
  EXPECT_EQ(mujoco_guard_detail::t_state.guard, nullptr);
}

TEST(MujocoErrorGuard, AnErrorOnOneThreadLeavesAnotherThreadsRunAlone) {
  const std::shared_ptr<const mjModel> model = box_model();
  double reference = 0;
  {
    MujocoWorld world(model);
    reference = drop(world, 2000);
  }
  std::atomic<bool> running{false};
  std::atomic<int> raised{0};
  // The runner: halfway through its drop it waits until the other thread has raised an
  // error, so that error falls in the middle of its run.
  double runner_height = 0;
  std::string runner_error;
  std::thread runner([&] {
    try {
      MujocoWorld world(model);
      drop(world, 1000);
      running = true;
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
      while (raised == 0 && std::chrono::steady_clock::now() < until) std::this_thread::yield();
      runner_height = drop(world, 1000);
    } catch (const std::exception& e) {
      runner_error = e.what();
    }
  });
  std::vector<std::string> errors;
  double raiser_height = 0;
  std::thread raiser([&] {
    MujocoWorld world(model);
    while (!running) std::this_thread::yield();
    for (int k = 0; k < 50; ++k) {
      errors.push_back(error_of([&] { zero_ray(world); }));
      ++raised;
    }
    world.data()->pstack = world.data()->nstack;
    errors.push_back(error_of([&] { world.step(); }));
    // The thread that raised runs MuJoCo as before.
    raiser_height = drop(world, 2000);
  });
  raiser.join();
  runner.join();
  ASSERT_EQ(errors.size(), 51u);
  for (int k = 0; k < 50; ++k) EXPECT_EQ(errors[k], kZeroRayError) << k;
  EXPECT_EQ(errors.back(), "MuJoCo error: Stack overflow");
  EXPECT_EQ(runner_error, "");
  EXPECT_EQ(runner_height, reference);  // bit for bit: nothing reached its run
  EXPECT_EQ(raiser_height, reference);
}

TEST(MujocoErrorGuardDeathTest, AnErrorOutsideEveryGuardEndsTheProcessWithItsMessage) {
  // Returning would let MuJoCo compute on past its error; no exception may cross its frames.
  EXPECT_DEATH(
      {
        install_mujoco_handlers();
        mju_error("no guard here");
      },
      "MuJoCo error outside a guarded call: no guard here");
}

}  // namespace
}  // namespace snav::sim
