find_package(benchmark REQUIRED)
add_executable(tsdbench bench_plan.cpp)
target_link_libraries(tsdbench PRIVATE tsd::planning benchmark::benchmark)
target_compile_definitions(tsdbench PRIVATE TSD_MAPS_DIR="${CMAKE_SOURCE_DIR}/maps")
