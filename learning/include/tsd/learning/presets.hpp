#pragma once
// Named training configurations: the paper's Table 2, and ours for this machine.

#include <string>

#include "tsd/learning/trainer.hpp"

namespace tsd::learning {

/// Table 2 exactly: 4 × 256 ReLU, α 0.001, γ 0.99, batch 512, |D| 10⁷, N_ep 500, N_iter 200,
/// T_K 32, N_test 30, P_success 0.98, ε 1.0 → 0.1; one-step targets, squared loss, no
/// demonstrations.
TrainConfig paper_preset();

/// Ours (docs/paper-mapping.md): 3 × 256, batch 64, α 5·10⁻⁴, Double DQN with Huber loss,
/// 10-step returns, 300 scripted demonstrations kept in their own memory (50 % of each batch)
/// with DQfD's large-margin loss and 10,000 pre-training updates on them, the scripted pusher
/// taking over a stalled agent, units measured on a weight average, ε 0.5 → 0.05 over 300
/// episodes, units of 100 episodes, 100 updates per episode, the target every 4 episodes, 100
/// test episodes per unit confirmed on 1,000 more, measured acting with ε 0.03.
TrainConfig fast_preset();

/// "paper" or "fast"; throws Error(kUsage) for anything else.
TrainConfig preset_named(const std::string& name);

}  // namespace tsd::learning
