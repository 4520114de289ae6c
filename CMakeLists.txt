cmake_minimum_required(VERSION 3.20)
project(drpack VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(DRPACK_BUILD_TESTS "Build the test suite" ON)
option(DRPACK_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)
option(DRPACK_FUZZ "Build the readers' libFuzzer targets (clang; scripts/dev/fuzz.sh)" OFF)
option(DRPACK_NATIVE "Tune for the build machine (-march=native)" OFF)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

# The optional parts are on by default where what they need is found, and off otherwise: configure
# says which part it leaves out and why, and never stops on one.
# The Python module (python/): needs pybind11 (Debian pybind11-dev) and a Python with its headers.
# Another Python: -DPython3_EXECUTABLE=/usr/bin/python3.
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  set(PYBIND11_FINDPYTHON ON)  # pybind11 takes the Python found above
  find_package(pybind11 CONFIG QUIET)
endif()
option(DRPACK_PYTHON "Build the Python module drpack (pybind11)" ${pybind11_FOUND})
# The LAMMPS engine (`engine.backend = "lammps"`): needs liblammps and MPI (Debian liblammps-dev,
# mpi-default-dev), found without LAMMPS's own package (cmake/FindLAMMPSLibrary.cmake says why).
find_package(LAMMPSLibrary)
option(DRPACK_LAMMPS "Build the LAMMPS engine (liblammps)" ${LAMMPSLibrary_FOUND})
if(DRPACK_LAMMPS AND NOT LAMMPSLibrary_FOUND)
  message(FATAL_ERROR "DRPACK_LAMMPS=ON, but liblammps, its headers or MPI's C++ library were not "
                      "found (Debian: liblammps-dev mpi-default-dev)")
endif()
if(NOT DRPACK_PYTHON AND NOT pybind11_FOUND)
  message(WARNING "drpack is built without its Python module: pybind11 or Python's headers were "
                  "not found (Debian: pybind11-dev python3-dev; scripts/deps.sh installs them)")
endif()
if(NOT DRPACK_LAMMPS AND NOT LAMMPSLibrary_FOUND)
  message(WARNING "drpack is built without its LAMMPS engine: liblammps or MPI was not found "
                  "(Debian: liblammps-dev mpi-default-dev; scripts/deps.sh installs them)")
endif()

find_package(OpenMP REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)

file(GLOB_RECURSE DRPACK_SOURCES CONFIGURE_DEPENDS src/drpack/*.cpp)
# The commit the build is made from (drpack::build_commit, core/version.hpp), looked up at every
# build and rewritten only when it changes.
set(DRPACK_COMMIT_SOURCE ${PROJECT_BINARY_DIR}/generated/build_commit.cpp)
add_custom_target(drpack_commit BYPRODUCTS ${DRPACK_COMMIT_SOURCE}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${DRPACK_COMMIT_SOURCE}
          -P ${PROJECT_SOURCE_DIR}/cmake/WriteCommit.cmake
  COMMENT "drpack: the build's commit" VERBATIM)
set_source_files_properties(${DRPACK_COMMIT_SOURCE} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
list(APPEND DRPACK_SOURCES ${DRPACK_COMMIT_SOURCE})
if(NOT DRPACK_LAMMPS)
  list(FILTER DRPACK_SOURCES EXCLUDE REGEX "engine/lammps_(engine|link)\\.cpp$")
endif()
# The library, once for the CLI and the tests (drpack_lib) and, with the Python module, once more
# position independent (python/CMakeLists.txt): -fPIC slows the engine (measured:
# docs/PERFORMANCE.md, "Scaling from 2k to 1M spheres").
function(drpack_add_library name)
  add_library(${name} STATIC ${DRPACK_SOURCES})
  add_dependencies(${name} drpack_commit)
  # Compiled in batches of 8 files (a unity build): it builds faster and leaves the engine's speed
  # within the noise (measured: docs/PERFORMANCE.md, "The library as a unity build").
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  # Floating point that vectorises but rounds exactly as written (no fast-math):
  #  -fno-math-errno: sqrt is one instruction, not a compare and a possible library call;
  #  -fno-trapping-math: the SIMD contact loop may evaluate both sides of a select (no FP traps are
  #   ever enabled, so this changes no result);
  #  -ffp-contract=off: no FMA contraction, so the SIMD clones and the scalar reference path round
  #   alike and results do not depend on whether the CPU has FMA.
  target_compile_options(${name} PUBLIC -fno-math-errno -fno-trapping-math -ffp-contract=off)
  if(DRPACK_NATIVE)
    target_compile_options(${name} PUBLIC -march=native)
  endif()
  target_compile_definitions(${name} PUBLIC DRPACK_VERSION="${PROJECT_VERSION}")
  target_link_libraries(${name} PUBLIC OpenMP::OpenMP_CXX fmt::fmt spdlog::spdlog
    Eigen3::Eigen nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
  if(DRPACK_LAMMPS)
    target_compile_definitions(${name} PUBLIC DRPACK_HAVE_LAMMPS)
    target_link_libraries(${name} PUBLIC LAMMPS::lammps)
  endif()
endfunction()
include(GNUInstallDirs)
drpack_add_library(drpack_lib)
# Installed as libdrpack.a, imported by find_package(drpack) as drpack::drpack.
set_target_properties(drpack_lib PROPERTIES OUTPUT_NAME drpack EXPORT_NAME drpack)
add_library(drpack::drpack ALIAS drpack_lib)

file(GLOB DRPACK_APP_SOURCES CONFIGURE_DEPENDS app/*.cpp)
add_executable(drpack ${DRPACK_APP_SOURCES})
set_target_properties(drpack PROPERTIES UNITY_BUILD ON)  # CLI11's headers dominate each file
target_compile_options(drpack PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(drpack PRIVATE drpack_lib CLI11::CLI11)

if(DRPACK_PYTHON)
  add_subdirectory(python)
endif()
if(DRPACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(scripts)  # the studies' and benchmarks' programs
endif()
include(cmake/Install.cmake)
if(DRPACK_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
