# The corpus replay of the fuzz targets, in the normal suite (scripts/fuzz.sh runs the fuzzers).
add_executable(fuzz_replay replay.cpp)
target_link_libraries(fuzz_replay PRIVATE mhbs::mhbs mhbs_own_flags)
add_test(NAME fuzz.replay_corpus COMMAND fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
