// BM_SimStep: control steps of the pushing environment (PushEnv::step: the drive controller,
// 10 Box2D sub-steps, observation, reward with two wall-gap queries). BM_Box2dBareStep: the same
// bodies, shapes, joint and sub-steps in a bare b2World with a one-line drive, its floor. Both
// run the same scenario: the robot pushes the pallet from the middle of the 6 m SLE for 5 s
// (25 control steps, clear of the walls), then everything restarts.

#include <benchmark/benchmark.h>

#include "tsd/sim/bare_scene.hpp"
#include "tsd/sim/push_env.hpp"

namespace {

using namespace tsd;

constexpr int kPushSteps = 25;

void BM_SimStep(benchmark::State& state) {
  auto env = sim::PushEnv::sle(6, sim::EnvConfig{});
  const sim::EpisodeStart start{Pose{{-0.75, 0}, 0}, Pose{{0, 0}, 0}};
  env->reset_to(start);
  int i = 0;
  for (auto _ : state) {
    const StepOutcome out = env->step(sim::kF);
    benchmark::DoNotOptimize(out.reward);
    if (++i % kPushSteps == 0) {
      state.PauseTiming();
      env->reset_to(start);
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
  // Simulated seconds per wall second.
  state.counters["realtime_x"] = benchmark::Counter(static_cast<double>(state.iterations()) * 0.2,
                                                    benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimStep);

void BM_Box2dBareStep(benchmark::State& state) {
  sim::BareBox2dScene scene{sim::SimConfig{}};
  int i = 0;
  for (auto _ : state) {
    scene.control_step(0.3);
    benchmark::DoNotOptimize(scene.pallet_x());
    if (++i % kPushSteps == 0) {
      state.PauseTiming();
      scene.restart();
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Box2dBareStep);

}  // namespace
