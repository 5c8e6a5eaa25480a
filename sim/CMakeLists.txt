# Box2D stays inside this module: no Box2D header in include/.
add_library(tsd_sim
  src/sim_config.cpp
  src/push_world.cpp
  src/floor_friction.cpp
  src/mdp.cpp
  src/footprint.cpp
  src/push_env.cpp
  src/scripted_pusher.cpp
  src/rollout.cpp
  src/rollout_report.cpp
  src/tally.cpp
  src/bare_scene.cpp
  src/world_file.cpp
  src/turn_ahead.cpp
  src/wall_rays.cpp)
add_library(tsd::sim ALIAS tsd_sim)
target_include_directories(tsd_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tsd_sim PUBLIC tsd::geometry PRIVATE box2d::box2d fmt::fmt nlohmann_json::nlohmann_json)
