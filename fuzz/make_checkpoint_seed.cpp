// Writes the checkpoint target's seed input (a real checkpoint of its trainer) to the file named.

#include <cstdio>
#include <fstream>

#include "checkpoint_trainer.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_checkpoint_seed FILE\n");
    return 64;
  }
  const std::string seed = tsd::fuzz::checkpoint_seed();
  std::ofstream out(argv[1], std::ios::binary);
  out.write(seed.data(), static_cast<std::streamsize>(seed.size()));
  return out.flush() ? 0 : 73;
}
