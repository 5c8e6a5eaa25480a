set(TSD_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(tsd_version_stamp
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DPROJECT_VERSION=${PROJECT_VERSION}
          -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/src/version.cpp.in -DOUTPUT=${TSD_VERSION_CPP}
          -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${TSD_VERSION_CPP}
  COMMENT "Stamping the git commit")
add_library(tsd_core
  src/error.cpp
  src/atomic_file.cpp
  src/sha256.cpp
  src/ending.cpp
  src/parallel.cpp
  ${TSD_VERSION_CPP})
add_dependencies(tsd_core tsd_version_stamp)
add_library(tsd::core ALIAS tsd_core)
target_include_directories(tsd_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tsd_core PUBLIC fmt::fmt)
find_package(Threads REQUIRED)
target_link_libraries(tsd_core PRIVATE Threads::Threads)
