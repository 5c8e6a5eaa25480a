configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
add_library(tsd_core
  src/error.cpp
  src/atomic_file.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_library(tsd::core ALIAS tsd_core)
target_include_directories(tsd_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tsd_core PUBLIC fmt::fmt)
