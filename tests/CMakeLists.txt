find_package(GTest REQUIRED)
include(GoogleTest)

set(TSD_MAPS_DIR ${CMAKE_SOURCE_DIR}/maps)

add_executable(geometry_tests
  geometry/test_map_io.cpp
  geometry/test_workspace.cpp
  geometry/test_midpoints.cpp
  geometry/test_split.cpp
  geometry/test_clearance.cpp
  geometry/test_occupancy_grid.cpp)
# Tests of the geometry module may look inside it (exact EPECK points of split_segment; GEOS
# measures of traced grids; OpenCV writes their test images).
target_include_directories(geometry_tests PRIVATE ${CMAKE_SOURCE_DIR}/geometry/src)
target_link_libraries(geometry_tests PRIVATE tsd::geometry CGAL::CGAL GEOS::geos_c tsd_opencv GTest::gtest_main)
target_compile_definitions(geometry_tests PRIVATE TSD_MAPS_DIR="${TSD_MAPS_DIR}")

add_executable(planning_tests
  planning/test_funnel.cpp
  planning/test_planner.cpp
  planning/test_properties.cpp
  planning/test_writers.cpp)
target_include_directories(planning_tests PRIVATE ${CMAKE_SOURCE_DIR}/planning/src)
target_link_libraries(planning_tests PRIVATE tsd::planning nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(planning_tests PRIVATE TSD_MAPS_DIR="${TSD_MAPS_DIR}")

gtest_discover_tests(geometry_tests PROPERTIES TIMEOUT 120)
gtest_discover_tests(planning_tests PROPERTIES TIMEOUT 300)

# The command-line contract: exit codes, error lines, output files (tests/apps/cli_tests.sh).
add_test(NAME cli.tsdplan
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/tsdplan_cli.sh $<TARGET_FILE:tsdplan> ${TSD_MAPS_DIR})
set_tests_properties(cli.tsdplan PROPERTIES TIMEOUT 300)

add_executable(sim_tests sim/test_physics.cpp sim/test_env.cpp sim/test_world_file.cpp)
target_link_libraries(sim_tests PRIVATE tsd::sim GTest::gtest_main)
target_compile_definitions(sim_tests PRIVATE TSD_WORLDS_DIR="${CMAKE_SOURCE_DIR}/worlds")
gtest_discover_tests(sim_tests PROPERTIES TIMEOUT 300)
add_test(NAME cli.tsdsim
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/tsdsim_cli.sh $<TARGET_FILE:tsdsim> ${TSD_MAPS_DIR})
set_tests_properties(cli.tsdsim PROPERTIES TIMEOUT 300)

add_executable(learning_tests learning/test_cartpole.cpp learning/test_config_fields.cpp learning/test_kernels.cpp learning/test_mlp.cpp learning/test_dqn.cpp learning/test_trainer.cpp)
target_include_directories(learning_tests PRIVATE ${CMAKE_SOURCE_DIR}/learning/src)
target_link_libraries(learning_tests PRIVATE tsd::learning GTest::gtest_main)
gtest_discover_tests(learning_tests PROPERTIES TIMEOUT 300)

add_executable(modelio_tests modelio/test_model_dir.cpp)
target_link_libraries(modelio_tests PRIVATE tsd::modelio GTest::gtest_main)
gtest_discover_tests(modelio_tests PROPERTIES TIMEOUT 120)

add_executable(training_tests training/test_sle_training.cpp training/test_shipped_models.cpp)
target_link_libraries(training_tests PRIVATE tsd::training nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(training_tests PRIVATE TSD_MODELS_DIR="${CMAKE_SOURCE_DIR}/models")
gtest_discover_tests(training_tests PROPERTIES TIMEOUT 600)

add_executable(make_test_model apps/make_test_model.cpp)
target_link_libraries(make_test_model PRIVATE tsd::modelio)
add_test(NAME cli.tsdtrain
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/tsdtrain_cli.sh $<TARGET_FILE:tsdtrain> $<TARGET_FILE:tsdsim>
          $<TARGET_FILE:make_test_model>)
set_tests_properties(cli.tsdtrain PROPERTIES TIMEOUT 900)

add_executable(transport_tests transport/test_transport.cpp)
target_link_libraries(transport_tests PRIVATE tsd::transport tsd::planning tsd::training
                                              nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(transport_tests PRIVATE TSD_MAPS_DIR="${TSD_MAPS_DIR}"
                                                   TSD_MODELS_DIR="${CMAKE_SOURCE_DIR}/models")
gtest_discover_tests(transport_tests PROPERTIES TIMEOUT 300)
add_test(NAME cli.tsdtransport
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/tsdtransport_cli.sh $<TARGET_FILE:tsdtransport>
          $<TARGET_FILE:make_test_model> ${TSD_MAPS_DIR})
set_tests_properties(cli.tsdtransport PROPERTIES TIMEOUT 300)

add_executable(make_maps apps/make_maps.cpp)
target_link_libraries(make_maps PRIVATE tsd::geometry)
