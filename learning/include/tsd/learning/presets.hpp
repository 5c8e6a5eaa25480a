#pragma once
// Named training configurations: the paper's Table 2, and ours for this machine.

#include <string>

#include "tsd/learning/trainer.hpp"

namespace tsd::learning {

/// Table 2 exactly: 4 × 256 ReLU, α 0.001, γ 0.99, batch 512, |D| 10⁷, N_ep 500, N_iter 200,
/// T_K 32, N_test 30, P_success 0.98, ε 1.0 → 0.1; one-step targets, squared loss, no
/// demonstrations.
TrainConfig paper_preset();

/// Ours: Double DQN with Huber loss and n-step returns, scripted demonstrations in their own
/// memory with DQfD's large-margin loss, the scripted pusher taking over a stalled agent, units
/// confirmed on more episodes and measured acting with a little ε. The values, each with its
/// reason, are in presets.cpp; why each differs from the paper is in docs/paper-mapping.md.
TrainConfig fast_preset();

/// Ours, reinforcement learning alone: the fast preset's learner (Double DQN, Huber loss,
/// n-step returns) with hindsight experience replay and no teacher of any kind, measured and
/// shipped greedy.
TrainConfig rl_preset();

/// Ours, imitation alone: behaviour cloning of the demonstrator (the scripted pusher) on a
/// growing set of its episodes, no reward used (learning/imitation.hpp: DAgger with the expert
/// driving every round; `dagger_beta` below 1 hands steps over to the network); measured and
/// shipped greedy.
TrainConfig imitate_preset();

/// "paper", "fast", "rl" or "imitate"; throws Error(kUsage) for anything else.
TrainConfig preset_named(const std::string& name);

}  // namespace tsd::learning
