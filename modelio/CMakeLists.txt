# Model directories on disk: the learner's networks as safetensors + model.json.
add_library(tsd_modelio src/model_dir.cpp)
add_library(tsd::modelio ALIAS tsd_modelio)
target_include_directories(tsd_modelio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tsd_modelio PUBLIC tsd::learning PRIVATE nlohmann_json::nlohmann_json)
