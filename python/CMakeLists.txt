# The Python module `drpack` over drpack_lib: bindings only, no physics of its own.
find_package(Python3 COMPONENTS Interpreter Development.Module REQUIRED)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(drpack_python module.cpp case.cpp run.cpp specimen.cpp)
set_target_properties(drpack_python PROPERTIES OUTPUT_NAME drpack)
target_compile_options(drpack_python PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(drpack_python PRIVATE drpack_lib)
# The static library goes into a shared module, so it must be position independent;
# -fno-semantic-interposition lets the calls inside it stay direct and inlinable, as without -fPIC.
set_target_properties(drpack_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(drpack_lib PRIVATE -fno-semantic-interposition)
