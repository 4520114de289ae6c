# The C++ programs of the studies and benchmarks under scripts/, built with the library so that a
# change that breaks one fails the build. Each is build/NAME, as the docs that cite it run it.
file(GLOB_RECURSE drpack_script_programs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS drpack_script_programs)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
  target_link_libraries(${name} PRIVATE drpack_lib)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endforeach()
