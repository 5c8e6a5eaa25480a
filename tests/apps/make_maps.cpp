// Writes maps the project never tuned on (a spiral, a zigzag with sharp bends, a room with
// pillars) as WKT into a directory, for scripts/reproduce. Deterministic, and each file written
// whole through a rename, so jobs running at once may write the same files.

#include <iostream>

#include "tsd/core/atomic_file.hpp"
#include "tsd/core/error.hpp"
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
  try {
    for (const auto& [name, map] : maps) {
      tsd::write_file_atomic(dir + "/" + name + ".wkt", to_wkt(map) + "\n");
    }
  } catch (const tsd::Error& e) {
    std::cerr << "make_maps: " << e.subject() << ": " << e.what() << '\n';
    return 73;
  }
  return 0;
}
