find_package(Catch2 2.13 REQUIRED)
include(Catch)

# Catch2's main is compiled once; every test executable links this object library.
add_library(mhbs_catch_main OBJECT catch_main.cpp)
target_link_libraries(mhbs_catch_main PUBLIC Catch2::Catch2)
# The tests' standard: Catch2 enables its string_view printer by the standard it is compiled at,
# and clang's default (C++14) would leave the main without what the C++20 tests use.
target_compile_features(mhbs_catch_main PRIVATE cxx_std_20)
# Catch2's runner does no numerics: unoptimised it compiles in about half the time (22.6 s against
# 12.6 s here, measured beside two runs), and the tests' own code keeps the build's flags.
target_compile_options(mhbs_catch_main PRIVATE -O0)

# One test executable per folder under tests/ (tests/<area>/*.cpp -> test_<area>).
file(GLOB mhbs_test_areas LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area IN LISTS mhbs_test_areas)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${area} AND NOT area STREQUAL "consumer" AND NOT area STREQUAL "compile_fail" AND NOT area STREQUAL "scripts" AND NOT area STREQUAL "fuzz")
    file(GLOB area_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
    if(area_sources)
      add_executable(test_${area} ${area_sources} $<TARGET_OBJECTS:mhbs_catch_main>)
      target_link_libraries(test_${area} PRIVATE mhbs::mhbs mhbs_own_flags Catch2::Catch2)
      target_include_directories(test_${area} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      target_compile_definitions(test_${area} PRIVATE MHBS_PROJECT_VERSION="${PROJECT_VERSION}")
      # The golden hashes hold for the project's own Release flags only (tests/protocol/golden_test.cpp).
      if(CMAKE_BUILD_TYPE STREQUAL "Release" AND MHBS_NATIVE AND NOT CMAKE_CXX_FLAGS)
        target_compile_definitions(test_${area} PRIVATE MHBS_RELEASE_FLAGS=1)
      endif()
      # One OpenMP thread per test process: ctest runs tests side by side, and oversubscribed
      # OpenMP teams spin. Tests of thread counts set them explicitly.
      set(area_properties ENVIRONMENT "OMP_NUM_THREADS=1")
      # Full-size generation takes minutes per test: label `slow` (the sanitizer build skips it).
      if(area STREQUAL "generation")
        list(APPEND area_properties LABELS slow TIMEOUT 3600)
      endif()
      catch_discover_tests(test_${area} TEST_PREFIX "${area}: " PROPERTIES ${area_properties})
    endif()
  endif()
endforeach()

if(TARGET biaxial)
  add_test(NAME protocol.kill_midway_keeps_complete_rows
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/kill_midway.sh $<TARGET_FILE:biaxial> ${CMAKE_CURRENT_BINARY_DIR}/kill_midway)
  add_test(NAME protocol.resume_after_sigkill_is_bit_exact
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/resume_bit_exact.sh $<TARGET_FILE:biaxial> ${CMAKE_CURRENT_BINARY_DIR}/resume_bit_exact)
  # Many runs of the program: minutes under the sanitizers, whose build skips `slow`; the
  # checkpoint reader is still covered there by test_protocol and the fuzz corpus.
  set_tests_properties(protocol.resume_after_sigkill_is_bit_exact PROPERTIES LABELS slow)
  add_test(NAME protocol.cli_defaults_adapt_and_conflicts_are_refused
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/cli_defaults.sh $<TARGET_FILE:biaxial> ${CMAKE_CURRENT_BINARY_DIR}/cli_defaults)
endif()
if(TARGET calibration)
  add_test(NAME tools.calibration_scores_hand_made_folders
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/calibration_tool.sh $<TARGET_FILE:calibration> ${CMAKE_CURRENT_BINARY_DIR}/calibration_tool)
endif()
if(TARGET convergence)
  add_test(NAME tools.convergence_applies_the_library_tolerances
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/convergence_tool.sh $<TARGET_FILE:convergence> ${CMAKE_CURRENT_BINARY_DIR}/convergence_tool)
  # The docs' generated tables against the tracked results they come from, and the checker itself.
  add_test(NAME docs.generated_tables_match_their_results
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/docs_tables.sh --check $<TARGET_FILE_DIR:convergence>)
  add_test(NAME docs.table_check_fails_on_an_edited_results_file
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/docs_tables_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:convergence>
            ${CMAKE_CURRENT_BINARY_DIR}/docs_tables_test)
endif()

add_subdirectory(compile_fail)
add_subdirectory(fuzz)
add_subdirectory(consumer)
add_subdirectory(study)

# The include layering of include/mhbs/ (docs/architecture.md): the real tree holds it, and a
# fixture with one upward include is refused with the include named.
add_test(NAME architecture.layering
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
add_test(NAME architecture.layering_refuses_an_upward_include
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/scripts/layering_fixture -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(architecture.layering_refuses_an_upward_include PROPERTIES
  PASS_REGULAR_EXPRESSION "core/upward.hpp includes mhbs/protocol/biaxial_protocol.hpp: core/ may use only")
