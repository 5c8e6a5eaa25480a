add_library(tsd_planning
  src/planner_config.cpp
  src/route.cpp
  src/planner.cpp
  src/footprint_path.cpp
  src/footprint_route.cpp
  src/graph.cpp
  src/shortest_path.cpp
  src/paper_route.cpp
  src/bottleneck.cpp
  src/turn_room.cpp
  src/ompl_path.cpp
  src/geojson_writer.cpp
  src/svg_writer.cpp
  src/nav2_writer.cpp)
add_library(tsd::planning ALIAS tsd_planning)
target_include_directories(tsd_planning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(tsd_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(tsd_planning PUBLIC tsd::geometry
  PRIVATE Boost::graph nlohmann_json::nlohmann_json fmt::fmt ${OMPL_LIBRARY})
