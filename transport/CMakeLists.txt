# Algorithm 5: pushing through whole maps via sub-goals, over many seeded trials.
add_library(tsd_transport src/transport.cpp src/pursuit.cpp src/report.cpp src/svg.cpp
                          src/run_route.cpp)
add_library(tsd::transport ALIAS tsd_transport)
target_include_directories(tsd_transport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tsd_transport PUBLIC tsd::sim tsd::planning PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
