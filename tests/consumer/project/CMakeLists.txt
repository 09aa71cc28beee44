# A downstream project using mhbs either through find_package (MHBS_CONSUME=package) or
# add_subdirectory (MHBS_CONSUME=subdirectory, MHBS_SOURCE_DIR = the mhbs tree).
cmake_minimum_required(VERSION 3.21)
project(mhbs_consumer LANGUAGES CXX)
if(MHBS_CONSUME STREQUAL "subdirectory")
  add_subdirectory(${MHBS_SOURCE_DIR} mhbs)
else()
  find_package(mhbs 0.1 REQUIRED)
endif()
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE mhbs::mhbs)
