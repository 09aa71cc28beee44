# Compile-fail tests: each bad_<slot>.cpp composes a simulation with a wrong policy in one slot and
# must fail to build with simulation<>'s readable static_assert ("... does not satisfy mhbs::...").
# The targets are excluded from ALL; each ctest builds its target and passes only when the build
# output contains the message (a build that fails for another reason does not match).
# good_policy is the control: the same harness with valid policies must build.
set(mhbs_compile_fail_slots
  "contact_law\;mhbs::contact::ContactLaw"
  "integrator\;mhbs::integrate::Integrator"
  "neighbour\;mhbs::neighbour::NeighbourSearch"
  "boundary\;mhbs::boundary::Boundary")

foreach(entry IN LISTS mhbs_compile_fail_slots)
  list(GET entry 0 slot)
  list(GET entry 1 concept_name)
  add_executable(compile_fail_bad_${slot} EXCLUDE_FROM_ALL bad_${slot}.cpp)
  target_link_libraries(compile_fail_bad_${slot} PRIVATE mhbs::mhbs mhbs_own_flags)
  add_test(NAME compile_fail.bad_${slot}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target compile_fail_bad_${slot})
  set_tests_properties(compile_fail.bad_${slot} PROPERTIES
    PASS_REGULAR_EXPRESSION "Config::${slot} does not satisfy ${concept_name}"
    RESOURCE_LOCK mhbs_build_tree
    LABELS compile_fail)
endforeach()

# One member missing from an otherwise complete law: the message names the concept and the
# compiler's note names the missing function.
add_executable(compile_fail_bad_contact_law_stiffness EXCLUDE_FROM_ALL bad_contact_law_stiffness.cpp)
target_link_libraries(compile_fail_bad_contact_law_stiffness PRIVATE mhbs::mhbs mhbs_own_flags)
add_test(NAME compile_fail.bad_contact_law_stiffness
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target compile_fail_bad_contact_law_stiffness)
set_tests_properties(compile_fail.bad_contact_law_stiffness PROPERTIES
  PASS_REGULAR_EXPRESSION "Config::contact_law does not satisfy mhbs::contact::ContactLaw.*L::stiffness"
  RESOURCE_LOCK mhbs_build_tree
  LABELS compile_fail)

add_executable(compile_fail_good_policy EXCLUDE_FROM_ALL good_policy.cpp)
target_link_libraries(compile_fail_good_policy PRIVATE mhbs::mhbs mhbs_own_flags)
add_test(NAME compile_fail.good_policy
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target compile_fail_good_policy)
set_tests_properties(compile_fail.good_policy PROPERTIES RESOURCE_LOCK mhbs_build_tree LABELS compile_fail)
