# CGAL, GEOS, OpenCV and yaml-cpp stay inside this module: none of their headers in include/.
add_library(tsd_geometry
  src/map.cpp
  src/map_io.cpp
  src/geos_context.cpp
  src/workspace.cpp
  src/midpoints.cpp
  src/nearest.cpp
  src/split.cpp
  src/clearance.cpp
  src/footprint_space.cpp
  src/passage.cpp
  src/units_check.cpp
  src/simplify.cpp
  src/geos_convert.cpp
  src/navmesh.cpp
  src/generators.cpp
  src/occupancy_grid.cpp
  src/grid_raster.cpp
  src/grid_vectorise.cpp)
add_library(tsd::geometry ALIAS tsd_geometry)
target_include_directories(tsd_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tsd_geometry PUBLIC tsd::core PRIVATE CGAL::CGAL GEOS::geos_c tsd_opencv yaml-cpp)
