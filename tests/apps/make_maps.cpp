// Writes maps the project never tuned on (a spiral, a zigzag with sharp bends, a room with
// pillars) as WKT into a directory, for scripts/reproduce. Deterministic.

#include <fstream>
#include <iostream>

#include "tsd/geometry/generators.hpp"
#include "tsd/geometry/map_io.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_maps DIR\n";
    return 64;
  }
  using namespace tsd::geometry;
  const std::string dir = argv[1];
  const std::pair<const char*, Map> maps[] = {
      {"spiral", make_spiral(8, 4.5, 3.0)},
      {"zigzag", make_zigzag(6, 7.0, 120.0, 3.0)},
      {"pillared_room", make_pillared_room(24.0, 16.0, 1.0, 4.0)},
  };
  for (const auto& [name, map] : maps) {
    std::ofstream out(dir + "/" + name + ".wkt");
    out << to_wkt(map) << '\n';
    if (!out) {
      std::cerr << "make_maps: cannot write " << dir << "/" << name << ".wkt\n";
      return 73;
    }
  }
  return 0;
}
