#pragma once
// Ours, beside the SLE: the pushing skill imitated from the scripted pusher as tsdtransport runs
// it — whole runs through training courses, sub-goal after sub-goal, recoveries and their
// re-planned routes included — so that the network also learns the states only a run meets
// (a pallet wedged in a corner as narrow as itself, backed off from and pushed on along a route
// planned afresh from where it is).

#include <cstdint>
#include <functional>
#include <vector>

#include "tsd/learning/trainer.hpp"
#include "tsd/sim/push_env.hpp"

namespace tsd::training {

/// learning::imitate_episodes on transport runs (`tsdtrain --in-transport`): each episode a run
/// of transport::run_trial with tsdtransport's defaults (recovery on, 1,000 steps a leg) along
/// the route planned for the pallet's rectangle (planning::Method::kFootprint, `lmax_m` legs)
/// through one of `courses` — from its route's first sub-goal, for at a corridor's end the robot
/// has no room behind the pallet — with `env`'s physics and observation; every state labelled by
/// the scripted pusher told the route ahead and the walls (sim::scripted_policy), which drives
/// when the round's β says; each round measured by runs of the greedy network on fresh seeds
/// (TrainConfig::eval_epsilon's random actions). Deterministic for a seed, the same for any
/// thread count. Error(kUsage) when no course has such a route.
learning::TrainResult imitate_in_transport(
    const std::vector<sim::Course>& courses, const sim::EnvConfig& env, double lmax_m,
    const learning::TrainConfig& config, std::uint64_t seed, int threads = 1,
    const std::function<void(const learning::TrainProgress&)>& on_progress = {});

}  // namespace tsd::training
