# Consumer tests: a tiny downstream project built against an installed mhbs (find_package) and
# against the source tree (add_subdirectory), then run.
set(consumer_src ${CMAKE_CURRENT_SOURCE_DIR}/project)
set(consumer_bin ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME consumer.install
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${consumer_bin}/prefix)
add_test(NAME consumer.find_package
  COMMAND ${CMAKE_COMMAND} -E env CMAKE_PREFIX_PATH=${consumer_bin}/prefix
          ${CMAKE_CTEST_COMMAND} --build-and-test ${consumer_src} ${consumer_bin}/package
          --build-generator ${CMAKE_GENERATOR} --build-options -DMHBS_CONSUME=package
          --test-command ${consumer_bin}/package/consumer)
set_tests_properties(consumer.find_package PROPERTIES DEPENDS consumer.install)
add_test(NAME consumer.add_subdirectory
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${consumer_src} ${consumer_bin}/subdirectory
          --build-generator ${CMAKE_GENERATOR}
          --build-options -DMHBS_CONSUME=subdirectory -DMHBS_SOURCE_DIR=${PROJECT_SOURCE_DIR}
          --test-command ${consumer_bin}/subdirectory/consumer)
set_tests_properties(consumer.install consumer.find_package consumer.add_subdirectory PROPERTIES RESOURCE_LOCK consumer)
