# Every examples/*.cpp is one program of the same name.
file(GLOB mhbs_examples CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src IN LISTS mhbs_examples)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE mhbs::mhbs mhbs_own_flags)
endforeach()
