// Writes a model directory with a small random network, for the tsdtrain CLI tests.

#include <iostream>

#include "tsd/modelio/model_dir.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_test_model DIR\n";
    return 64;
  }
  const tsd::learning::Mlp net(tsd::learning::MlpShape{18, {16, 16}, 8}, 1);
  tsd::modelio::ModelInfo info;
  info.shape = net.shape();
  info.sle_m = 6;
  info.command = "make_test_model";
  tsd::modelio::save_model(argv[1], net, info);
  return 0;
}
