# The Python module `drpack` over drpack_lib: bindings only, no physics of its own.
find_package(Python3 COMPONENTS Interpreter Development.Module REQUIRED)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)
# NO_EXTRAS: no link-time optimisation of the bindings (it buys nothing there and made each link
# of the module a serial LTO run).
pybind11_add_module(drpack_python NO_EXTRAS module.cpp case.cpp run.cpp specimen.cpp)
# One translation unit (a unity build): pybind11's headers are most of each file's compile time.
set_target_properties(drpack_python PROPERTIES OUTPUT_NAME drpack UNITY_BUILD ON)
target_compile_options(drpack_python PRIVATE -Wall -Wextra -Wpedantic)
# The static library goes into a shared module, so it must be position independent. Its own copy:
# the CLI's drpack_lib stays without -fPIC, which slows the engine (measured: docs/PERFORMANCE.md,
# "Scaling from 2k to 1M spheres").
# -fno-semantic-interposition lets the calls inside it stay direct and inlinable.
drpack_add_library(drpack_lib_pic)
set_target_properties(drpack_lib_pic PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(drpack_lib_pic PRIVATE -fno-semantic-interposition)
target_link_libraries(drpack_python PRIVATE drpack_lib_pic)
