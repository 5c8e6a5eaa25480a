# Fuzz targets (docs/testing.md, "Fuzzing"): each reads one kind of input users hand to tsd.
# With TSD_FUZZ (clang; scripts/fuzz) they are libFuzzer programs; otherwise each is a replay
# program that runs the committed corpus once, as a test.
set(TSD_FUZZ_TARGETS wkt_plan map_server model_dir summary checkpoint)

add_library(tsd_fuzz_common STATIC fuzz_input.cpp checkpoint_trainer.cpp)
target_link_libraries(tsd_fuzz_common PUBLIC tsd::core tsd::learning tsd::sim tsd::training
                                      PRIVATE nlohmann_json::nlohmann_json)

add_executable(make_checkpoint_seed make_checkpoint_seed.cpp)
target_link_libraries(make_checkpoint_seed PRIVATE tsd_fuzz_common)

foreach(t ${TSD_FUZZ_TARGETS})
  if(TSD_FUZZ)
    add_executable(fuzz_${t} ${t}.cpp)
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${t} ${t}.cpp replay_main.cpp)
    add_test(NAME fuzz.${t} COMMAND fuzz_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
    set_tests_properties(fuzz.${t} PROPERTIES TIMEOUT ${TSD_TIMEOUT_300} LABELS fuzz)
  endif()
  target_link_libraries(fuzz_${t} PRIVATE tsd_fuzz_common tsd::geometry tsd::planning
                                          tsd::transport tsd::training)
endforeach()
