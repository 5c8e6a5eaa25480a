add_library(tsd_app_common STATIC app_common.cpp)
target_include_directories(tsd_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tsd_app_common PUBLIC tsd::core tsd::geometry CLI11::CLI11)

add_executable(tsdplan tsdplan.cpp)
target_link_libraries(tsdplan PRIVATE tsd_app_common tsd::planning tsd::viewer)

add_executable(tsdsim tsdsim.cpp)
target_link_libraries(tsdsim PRIVATE tsd_app_common tsd::sim tsd::training tsd::viewer_runs fmt::fmt)

add_executable(tsdtrain tsdtrain.cpp tsdtrain_cli.cpp train_progress.cpp)
target_link_libraries(tsdtrain PRIVATE tsd_app_common tsd::training fmt::fmt)

add_executable(tsdtransport tsdtransport.cpp tsdtransport_cli.cpp tsdtransport_outputs.cpp)
target_link_libraries(tsdtransport PRIVATE tsd_app_common tsd::planning tsd::training tsd::transport
                                           tsd::viewer_runs
                                           fmt::fmt)
