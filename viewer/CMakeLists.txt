# HTML pages of maps, routes and recorded runs (tsdplan/tsdtransport/tsdsim --html). The page's
# script and style are real files in web/, embedded at build time.
set(TSD_VIEWER_WEB ${CMAKE_CURRENT_SOURCE_DIR}/web/page.html ${CMAKE_CURRENT_SOURCE_DIR}/web/replay.js
                   ${CMAKE_CURRENT_SOURCE_DIR}/web/replay.css)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/assets.cpp
          -DWEB=${CMAKE_CURRENT_SOURCE_DIR}/web -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_assets.cmake
  DEPENDS ${TSD_VIEWER_WEB} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_assets.cmake
  COMMENT "Embedding the viewer's page, script and style")
add_library(tsd_viewer src/page.cpp src/trial_pick.cpp src/plan_scene.cpp
                       ${CMAKE_CURRENT_BINARY_DIR}/assets.cpp)
add_library(tsd::viewer ALIAS tsd_viewer)
target_include_directories(tsd_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tsd_viewer PUBLIC tsd::core tsd::geometry tsd::planning
                                 PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
# Scenes of runs (transport trials, sim episodes, re-run for the page): apart, so that tsdplan's
# pages do not bring in the simulator.
add_library(tsd_viewer_runs src/run_scenes.cpp)
add_library(tsd::viewer_runs ALIAS tsd_viewer_runs)
target_link_libraries(tsd_viewer_runs PUBLIC tsd::viewer tsd::sim tsd::transport PRIVATE fmt::fmt)
