#pragma once
// Model directories (CONTRACTS.md "Models"): weights.safetensors (readable from Python's
// safetensors), model.json (layout, observation and action definitions, SLE size, training
// command, seed, commit, evaluation) and training.csv (the learning curve).

#include <string>

#include "tsd/learning/mlp.hpp"

namespace tsd::modelio {

/// What model.json records besides the weights. `extra_json` is a JSON object (as text) with
/// the training and evaluation records, merged in as they are.
struct ModelInfo {
  learning::MlpShape shape;
  double sle_m = 0.0;   ///< m, side of the SLE it was trained in
  std::string command;  ///< the tsdtrain command line that made it
  std::uint64_t seed = 0;
  std::string commit;  ///< git commit of the code that trained it
  /// How the model acts: with this chance a uniformly random action instead of the greedy one
  /// (it breaks the loops a deterministic policy can fall into). 0: greedy. Absent in older
  /// model.json files: 0.
  double act_epsilon = 0.0;
  /// What the network reads (model.json "observation"); empty: the paper's eq. (3).
  std::string observation;
  std::string extra_json = "{}";
};

/// Writes weights.safetensors and model.json into `dir` (created if missing), each through a
/// temporary file and a rename. Throws Error(kCantCreate) when it cannot.
void save_model(const std::string& dir, const learning::Mlp& net, const ModelInfo& info);

/// A loaded model.
struct LoadedModel {
  learning::Mlp net;
  ModelInfo info;
};

/// Reads a model directory. Throws Error(kNoInput) when a file is missing or unreadable and
/// Error(kInvalidData) — naming the file and what is wrong — when it is truncated, corrupt, or
/// of another layout than model.json says.
LoadedModel load_model(const std::string& dir);

/// The safetensors bytes of `net` (tensors "layers.<l>.weight" [out, in] row-major and
/// "layers.<l>.bias" [out], F32, little-endian).
std::string to_safetensors(const learning::Mlp& net);

}  // namespace tsd::modelio
