find_package(benchmark REQUIRED)
# Every benchmarks/*.cpp is one Google Benchmark program.
file(GLOB mhbs_benchmarks CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src IN LISTS mhbs_benchmarks)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE mhbs::mhbs mhbs_own_flags benchmark::benchmark)
endforeach()

# Plain programs (not Google Benchmark) driven by their scripts: scaling of the step cost with the
# particle count and coordination (benchmarks/scaling/run_scaling.sh), and the stability study
# rows (benchmarks/stability/run_stability.sh).
foreach(name IN ITEMS scaling stability)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}/${name}.cpp)
  target_link_libraries(${name} PRIVATE mhbs::mhbs mhbs_own_flags)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()

# The speed-accuracy study's compile-time knobs (float, linked cells, Verlet skin) on the biaxial
# protocol of examples/biaxial.cpp (docs/speed-accuracy.md, "Knobs not re-measured on today's model").
add_executable(knobs ${CMAKE_CURRENT_SOURCE_DIR}/tradeoff/knobs.cpp)
target_link_libraries(knobs PRIVATE mhbs::mhbs mhbs_own_flags)
