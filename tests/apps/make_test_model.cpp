// Writes a model directory with a small random network, for the CLI tests: 18 inputs and 8
// outputs (the paper's MDP) unless INPUTS and OUTPUTS say otherwise. It records the default world,
// as tsdtrain does (a model.json without one was made before world files, on the joint).

#include <iostream>
#include <string>

#include "tsd/modelio/model_dir.hpp"
#include "tsd/sim/world_file.hpp"

int main(int argc, char** argv) {
  if (argc != 2 && argc != 4) {
    std::cerr << "usage: make_test_model DIR [INPUTS OUTPUTS]\n";
    return 64;
  }
  const int inputs = argc == 4 ? std::stoi(argv[2]) : 18;
  const int outputs = argc == 4 ? std::stoi(argv[3]) : 8;
  const tsd::learning::Mlp net(tsd::learning::MlpShape{inputs, {16, 16}, outputs}, 1);
  tsd::modelio::ModelInfo info;
  info.shape = net.shape();
  info.sle_m = 6;
  info.command = "make_test_model";
  info.extra_json = "{\"world\": " + tsd::sim::world_json(tsd::sim::SimConfig{}) + "}";
  tsd::modelio::save_model(argv[1], net, info);
  return 0;
}
