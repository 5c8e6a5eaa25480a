// BM_SimStep: control steps of the pushing environment (PushEnv::step: the drive controller,
// 10 Box2D sub-steps, observation, reward with two wall-gap queries). BM_Box2dBareStep: the same
// bodies, shapes, floor friction and sub-steps in a bare b2World with a one-line drive, its
// floor. Both run the same scenario: the robot pushes the pallet from the middle of the 6 m SLE
// for 5 s (25 control steps, clear of the walls), then everything restarts. The `_Joint` pair:
// the same on the friction joint (friction_grid 1), the default floor until 2026-12-25.

#include <benchmark/benchmark.h>

#include "tsd/sim/bare_scene.hpp"
#include "tsd/sim/push_env.hpp"

namespace {

using namespace tsd;

constexpr int kPushSteps = 25;

sim::SimConfig joint() {
  sim::SimConfig c;
  c.pallet_friction_grid = 1;
  return c;
}

void sim_step(benchmark::State& state, const sim::SimConfig& world) {
  sim::EnvConfig config;
  config.sim = world;
  auto env = sim::PushEnv::sle(6, config);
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
void BM_SimStep(benchmark::State& state) {
  sim_step(state, sim::SimConfig{});
}
BENCHMARK(BM_SimStep);
void BM_SimStep_Joint(benchmark::State& state) {
  sim_step(state, joint());
}
BENCHMARK(BM_SimStep_Joint);

void bare_step(benchmark::State& state, const sim::SimConfig& world) {
  sim::BareBox2dScene scene{world};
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
void BM_Box2dBareStep(benchmark::State& state) {
  bare_step(state, sim::SimConfig{});
}
BENCHMARK(BM_Box2dBareStep);
void BM_Box2dBareStep_Joint(benchmark::State& state) {
  bare_step(state, joint());
}
BENCHMARK(BM_Box2dBareStep_Joint);

}  // namespace
