cmake_minimum_required(VERSION 3.21)
project(mhbs VERSION 0.1.0 DESCRIPTION "2D DEM of methane-hydrate-bearing sediments" LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(OpenMP COMPONENTS CXX)

add_library(mhbs INTERFACE)
add_library(mhbs::mhbs ALIAS mhbs)
target_compile_features(mhbs INTERFACE cxx_std_20)
target_include_directories(mhbs INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mhbs INTERFACE Eigen3::Eigen fmt::fmt)
if(OpenMP_CXX_FOUND)
  target_link_libraries(mhbs INTERFACE OpenMP::OpenMP_CXX)
endif()

install(TARGETS mhbs EXPORT mhbs-targets)
install(DIRECTORY include/mhbs DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT mhbs-targets NAMESPACE mhbs:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mhbs)
configure_package_config_file(cmake/mhbs-config.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/mhbs-config.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mhbs)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mhbs-config-version.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mhbs-config.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/mhbs-config-version.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mhbs)

if(PROJECT_IS_TOP_LEVEL)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  option(MHBS_BUILD_TESTS "Build the tests" ON)
  option(MHBS_BUILD_EXAMPLES "Build the examples" ON)
  option(MHBS_BUILD_BENCHMARKS "Build the benchmarks" ON)
  option(MHBS_NATIVE "Compile our own targets for this machine (-march=native)" ON)
else()
  option(MHBS_BUILD_TESTS "Build the tests" OFF)
  option(MHBS_BUILD_EXAMPLES "Build the examples" OFF)
  option(MHBS_BUILD_BENCHMARKS "Build the benchmarks" OFF)
  option(MHBS_NATIVE "Compile our own targets for this machine (-march=native)" OFF)
endif()

# Flags for mhbs's own executables only; consumers never inherit them.
add_library(mhbs_own_flags INTERFACE)
target_compile_options(mhbs_own_flags INTERFACE -Wall -Wextra -Wpedantic
  # GCC 12 reports a false -Wrestrict inside std::string (GCC bug 105329).
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
# No errno from sqrt and no trapping on 1/0 in a select: without these GCC keeps branches in the
# contact and integration loops and does not vectorise them (results are unchanged: mhbs reads no
# errno and installs no FP trap handler). Consumers are advised to add them too (docs/performance.md, "What the compiler vectorises").
target_compile_options(mhbs_own_flags INTERFACE -fno-math-errno -fno-trapping-math)
if(MHBS_NATIVE)
  target_compile_options(mhbs_own_flags INTERFACE -march=native)
  # 256-bit vectors even where AVX-512 exists: the contact loop is made of indexed loads, and on
  # an AVX-512 machine (AMD EPYC, Zen 5; machine B of docs/performance.md) its 512-bit gathers ran
  # 14 % slower per contact row (docs/performance.md, "What the compiler vectorises"). Set MHBS_VECTOR_WIDTH to 512 to compare.
  set(MHBS_VECTOR_WIDTH 256 CACHE STRING "Preferred vector width in bits for our own targets (256 or 512)")
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-mprefer-vector-width=${MHBS_VECTOR_WIDTH} MHBS_HAS_PREFER_VECTOR_WIDTH)
  if(MHBS_HAS_PREFER_VECTOR_WIDTH)
    target_compile_options(mhbs_own_flags INTERFACE -mprefer-vector-width=${MHBS_VECTOR_WIDTH})
  endif()
endif()

if(MHBS_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(MHBS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MHBS_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
