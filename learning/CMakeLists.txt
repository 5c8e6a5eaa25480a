# Eigen only: the learner knows nothing of Box2D, CGAL or the simulator (it sees tsd::Environment).
add_library(tsd_learning
  src/mlp.cpp
  src/adam.cpp
  src/replay_buffer.cpp
  src/dqn.cpp
  src/trainer.cpp
  src/presets.cpp)
add_library(tsd::learning ALIAS tsd_learning)
target_include_directories(tsd_learning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tsd_learning PUBLIC tsd::core Eigen3::Eigen)
