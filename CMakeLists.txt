cmake_minimum_required(VERSION 3.25)
project(tsd VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Release keeps assert(), Eigen's and CGAL's checks (no NDEBUG): a broken invariant stops the
# program instead of going on wrong. Measured (docs/performance.md, "Assertions"): no difference
# beyond the machine's run-to-run noise.
set(CMAKE_CXX_FLAGS_RELEASE "-O3")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra -Wpedantic)
# No silent fusing of a * b + c: a product's rounding must not depend on whether the target has
# FMA, so the same source gives the same bits on every CPU (the learner's kernels fuse where
# they say so; docs/performance.md, "Vector units").
add_compile_options(-ffp-contract=off)
# GCC 12 warns falsely on std::string concatenation at -O3 (GCC bug 105329), and, once fmt 9's
# FMT_ASSERT is compiled in (no NDEBUG), on fmt's fill_t copy (-Wstringop-overflow, "writing 1
# byte into a region of size 0", inlined from fmt/core.h).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict -Wno-stringop-overflow)
endif()

option(TSD_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TSD_BUILD_BENCH "Build tsdbench (Google Benchmark)" ON)
option(TSD_FUZZ "Build the fuzz targets as libFuzzer programs (clang; scripts/fuzz)" OFF)

# Third-party libraries, all from Debian packages (scripts/install-deps).
find_package(CGAL REQUIRED)
find_package(GEOS 3.10 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(fmt REQUIRED)
find_package(ompl 1.5 REQUIRED)
find_package(box2d 2.4 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED)
# OpenCV's core, imgproc and imgcodecs alone (Debian ships their CMake package only with the
# whole of libopencv-dev): one imported target.
find_path(OPENCV_INCLUDE_DIR opencv2/imgproc.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(m core imgproc imgcodecs)
  find_library(OPENCV_${m}_LIBRARY NAMES opencv_${m} REQUIRED)
  list(APPEND OPENCV_LIBRARIES ${OPENCV_${m}_LIBRARY})
endforeach()
add_library(tsd_opencv INTERFACE)
target_include_directories(tsd_opencv SYSTEM INTERFACE ${OPENCV_INCLUDE_DIR})
target_link_libraries(tsd_opencv INTERFACE ${OPENCV_LIBRARIES})
# Only libompl itself: it carries its own Boost runtime dependencies.
find_library(OMPL_LIBRARY NAMES ompl HINTS ${OMPL_LIBRARY_DIRS} REQUIRED)

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(planning)
add_subdirectory(sim)
add_subdirectory(learning)
add_subdirectory(modelio)
add_subdirectory(training)
add_subdirectory(transport)
add_subdirectory(viewer)
add_subdirectory(apps)
add_subdirectory(maps/tools)

if(TSD_BUILD_TESTS)
  enable_testing()
  # Time limits scale for slow builds (scripts/test --sanitize sets 10).
  set(TSD_TIMEOUT_SCALE 1 CACHE STRING "factor on every test's time limit")
  foreach(t 120 300 600 900)
    math(EXPR TSD_TIMEOUT_${t} "${t} * ${TSD_TIMEOUT_SCALE}")
  endforeach()
  add_subdirectory(tests)
endif()
if(TSD_BUILD_TESTS OR TSD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(TSD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
