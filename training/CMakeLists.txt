# The simulator, the learner and model directories put together: what tsdtrain runs.
add_library(tsd_training src/sle_training.cpp src/courses.cpp src/transport_imitation.cpp)
add_library(tsd::training ALIAS tsd_training)
target_include_directories(tsd_training PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tsd_training PUBLIC tsd::sim tsd::learning tsd::geometry PRIVATE tsd::planning tsd::transport tsd::modelio fmt::fmt nlohmann_json::nlohmann_json)
