find_package(benchmark REQUIRED)
# Every benchmarks/*.cpp is one Google Benchmark program.
file(GLOB mhbs_benchmarks CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src IN LISTS mhbs_benchmarks)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE mhbs::mhbs mhbs_own_flags benchmark::benchmark)
endforeach()
