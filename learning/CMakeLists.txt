# Eigen only: the learner knows nothing of Box2D, CGAL or the simulator (it sees tsd::Environment).
find_package(Threads REQUIRED)
add_library(tsd_learning
  src/kernels.cpp
  src/team.cpp
  src/mlp.cpp
  src/adam.cpp
  src/replay_buffer.cpp
  src/dqn.cpp
  src/trainer.cpp
  src/imitation.cpp
  src/greedy_success.cpp
  src/presets.cpp
  src/config_fields.cpp)
# The vector kernels: each file built for its instruction set and called only on a CPU that has
# it (kernels.cpp chooses at run time), so one build runs everywhere and gives the same bits.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_sources(tsd_learning PRIVATE src/kernels_avx2.cpp src/kernels_avx512.cpp)
  set_source_files_properties(src/kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  set_source_files_properties(src/kernels_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f")
endif()
add_library(tsd::learning ALIAS tsd_learning)
target_include_directories(tsd_learning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tsd_learning PUBLIC tsd::core Eigen3::Eigen PRIVATE Threads::Threads)
