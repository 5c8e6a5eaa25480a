# make_warehouse writes maps/warehouse.yaml + .pgm; tests check the shipped files are its output.
add_executable(make_warehouse make_warehouse.cpp)
target_link_libraries(make_warehouse PRIVATE tsd::geometry)
