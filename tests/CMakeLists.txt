find_package(GTest REQUIRED)
include(GoogleTest)
# Every test sees tests/ (temp_dir.hpp: a fresh folder per test).
include_directories(${CMAKE_CURRENT_SOURCE_DIR})

set(TSD_MAPS_DIR ${CMAKE_SOURCE_DIR}/maps)

add_executable(geometry_tests
  geometry/test_map_io.cpp
  geometry/test_workspace.cpp
  geometry/test_midpoints.cpp
  geometry/test_split.cpp
  geometry/test_clearance.cpp
  geometry/test_passage.cpp
  geometry/test_footprint_space.cpp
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
  planning/test_writers.cpp
  planning/test_footprint_path.cpp)
target_include_directories(planning_tests PRIVATE ${CMAKE_SOURCE_DIR}/planning/src)
target_link_libraries(planning_tests PRIVATE tsd::planning nlohmann_json::nlohmann_json fmt::fmt GTest::gtest_main)
target_compile_definitions(planning_tests PRIVATE TSD_MAPS_DIR="${TSD_MAPS_DIR}")

gtest_discover_tests(geometry_tests PROPERTIES TIMEOUT ${TSD_TIMEOUT_120})

add_executable(viewer_tests viewer/test_page.cpp)
target_link_libraries(viewer_tests PRIVATE tsd::viewer GTest::gtest_main)
gtest_discover_tests(viewer_tests PROPERTIES TIMEOUT ${TSD_TIMEOUT_120})
gtest_discover_tests(planning_tests PROPERTIES TIMEOUT ${TSD_TIMEOUT_300})

# The command-line contract: exit codes, error lines, output files (tests/apps/cli_tests.sh).
add_test(NAME cli.tsdplan
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/tsdplan_cli.sh $<TARGET_FILE:tsdplan> ${TSD_MAPS_DIR})
set_tests_properties(cli.tsdplan PROPERTIES TIMEOUT ${TSD_TIMEOUT_300} LABELS slow)

# The --html pages in headless Chromium (skipped, exit 77, on a machine without it).
add_test(NAME browser.html_pages
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/html_pages.sh $<TARGET_FILE:tsdplan>
          $<TARGET_FILE:tsdtransport> $<TARGET_FILE:tsdsim> ${TSD_MAPS_DIR} ${CMAKE_SOURCE_DIR}/models)
set_tests_properties(browser.html_pages PROPERTIES TIMEOUT ${TSD_TIMEOUT_300} SKIP_RETURN_CODE 77
                     LABELS browser)

add_executable(sim_tests sim/test_physics.cpp sim/test_env.cpp sim/test_goal_heading.cpp
                         sim/test_world_file.cpp sim/test_route_view.cpp)
target_link_libraries(sim_tests PRIVATE tsd::sim fmt::fmt GTest::gtest_main)
target_compile_definitions(sim_tests PRIVATE TSD_WORLDS_DIR="${CMAKE_SOURCE_DIR}/worlds")
gtest_discover_tests(sim_tests PROPERTIES TIMEOUT ${TSD_TIMEOUT_300})
add_test(NAME cli.tsdsim
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/tsdsim_cli.sh $<TARGET_FILE:tsdsim> ${TSD_MAPS_DIR})
set_tests_properties(cli.tsdsim PROPERTIES TIMEOUT ${TSD_TIMEOUT_300} LABELS slow)

add_executable(learning_tests learning/test_cartpole.cpp learning/test_config_fields.cpp learning/test_kernels.cpp learning/test_mlp.cpp learning/test_dqn.cpp learning/test_trainer.cpp learning/test_imitation.cpp)
target_include_directories(learning_tests PRIVATE ${CMAKE_SOURCE_DIR}/learning/src)
target_link_libraries(learning_tests PRIVATE tsd::learning GTest::gtest_main)
# CartPole's 500,000-step budget is the learner's slow test (label slow; ctest -LE slow skips it).
gtest_discover_tests(learning_tests TEST_FILTER -CartPole.* PROPERTIES TIMEOUT ${TSD_TIMEOUT_300})
gtest_discover_tests(learning_tests TEST_FILTER CartPole.*
                     PROPERTIES TIMEOUT ${TSD_TIMEOUT_300} LABELS slow)

add_executable(modelio_tests modelio/test_model_dir.cpp)
target_link_libraries(modelio_tests PRIVATE tsd::modelio GTest::gtest_main)
gtest_discover_tests(modelio_tests PROPERTIES TIMEOUT ${TSD_TIMEOUT_120})

add_executable(training_tests training/test_sle_training.cpp training/test_shipped_models.cpp training/test_route_training.cpp)
target_link_libraries(training_tests PRIVATE tsd::training tsd::modelio nlohmann_json::nlohmann_json
                                             GTest::gtest_main)
target_compile_definitions(training_tests PRIVATE TSD_MODELS_DIR="${CMAKE_SOURCE_DIR}/models")
gtest_discover_tests(training_tests TEST_FILTER -SleTraining.*
                     PROPERTIES TIMEOUT ${TSD_TIMEOUT_600})
gtest_discover_tests(training_tests TEST_FILTER SleTraining.*
                     PROPERTIES TIMEOUT ${TSD_TIMEOUT_600} LABELS slow)

add_executable(make_test_model apps/make_test_model.cpp)
target_link_libraries(make_test_model PRIVATE tsd::modelio tsd::sim)
add_test(NAME cli.tsdtrain
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/tsdtrain_cli.sh $<TARGET_FILE:tsdtrain> $<TARGET_FILE:tsdsim>
          $<TARGET_FILE:make_test_model>)
set_tests_properties(cli.tsdtrain PROPERTIES TIMEOUT ${TSD_TIMEOUT_900} LABELS slow)
# SIGKILL at chosen points of a training run, then --resume: the same weights (cmp).
add_test(NAME cli.kill_resume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/kill_resume.sh $<TARGET_FILE:tsdtrain>)
set_tests_properties(cli.kill_resume PROPERTIES TIMEOUT ${TSD_TIMEOUT_600} LABELS slow)

add_executable(transport_tests transport/test_transport.cpp)
target_link_libraries(transport_tests PRIVATE tsd::transport tsd::planning tsd::training
                                              nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(transport_tests PRIVATE TSD_MAPS_DIR="${TSD_MAPS_DIR}"
                                                   TSD_MODELS_DIR="${CMAKE_SOURCE_DIR}/models")
gtest_discover_tests(transport_tests PROPERTIES TIMEOUT ${TSD_TIMEOUT_300})
add_test(NAME cli.tsdtransport
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/tsdtransport_cli.sh $<TARGET_FILE:tsdtransport>
          $<TARGET_FILE:make_test_model> ${TSD_MAPS_DIR})
set_tests_properties(cli.tsdtransport PROPERTIES TIMEOUT ${TSD_TIMEOUT_300} LABELS slow)

add_executable(make_maps apps/make_maps.cpp)
target_link_libraries(make_maps PRIVATE tsd::geometry)

# maps/warehouse.yaml: regenerated byte for byte, planned, and pushed through (100 trials).
add_test(NAME cli.warehouse
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/warehouse_cli.sh $<TARGET_FILE:make_warehouse>
          $<TARGET_FILE:tsdplan> $<TARGET_FILE:tsdtransport> $<TARGET_FILE:tsdsim> ${TSD_MAPS_DIR}
          ${CMAKE_SOURCE_DIR}/models)
set_tests_properties(cli.warehouse PROPERTIES TIMEOUT ${TSD_TIMEOUT_300} LABELS slow)

# docs/cli.md names every flag the programs' --help lists.
add_test(NAME cli.docs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/docs_cli.sh ${CMAKE_SOURCE_DIR}/docs/cli.md
          $<TARGET_FILE:tsdplan> $<TARGET_FILE:tsdsim> $<TARGET_FILE:tsdtrain> $<TARGET_FILE:tsdtransport>)
set_tests_properties(cli.docs PROPERTIES TIMEOUT ${TSD_TIMEOUT_120})
