find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per tier; each test is registered with a label so `ctest -L unit` etc. work.
function(drpack_test_tier tier)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${tier}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(drpack_${tier}_tests ${sources})
  # Compiled in batches of a few files (a unity build): most of a test file's compile time is the
  # headers it shares with the others, gtest's and the library's.
  set_target_properties(drpack_${tier}_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
  target_include_directories(drpack_${tier}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(drpack_${tier}_tests PRIVATE drpack_lib GTest::gtest_main)
  target_compile_options(drpack_${tier}_tests PRIVATE -Wall -Wextra -Wpedantic)
  target_compile_definitions(drpack_${tier}_tests PRIVATE
    DRPACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DRPACK_BINARY="$<TARGET_FILE:drpack>")
  drpack_discover_tier(${tier} ${ARGN})
endfunction()

# Each test runs on one thread (scripts/test.sh runs CTest with -j2), except where it says so: a
# test of the threads sets its count itself, and the tests marked PROCESSORS 2 below run on both
# cores and get them to themselves. The arguments after the tier: pairs of a gtest filter and the
# properties of the tests it picks ("|" between them); the tests no filter picks get
# OMP_NUM_THREADS=1 and nothing else.
function(drpack_discover_tier tier)
  set(taken "")
  set(groups ${ARGN})
  while(groups)
    list(POP_FRONT groups filter properties)
    string(REPLACE "|" ";" properties "${properties}")
    gtest_discover_tests(drpack_${tier}_tests TEST_FILTER "${filter}" DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS ${tier} ${properties})
    string(APPEND taken ":${filter}")
  endwhile()
  set(rest "*")
  if(taken)
    string(SUBSTRING "${taken}" 1 -1 taken)
    set(rest "-${taken}")
  endif()
  gtest_discover_tests(drpack_${tier}_tests TEST_FILTER "${rest}" DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${tier} ENVIRONMENT OMP_NUM_THREADS=1)
endfunction()

drpack_test_tier(unit)
drpack_test_tier(verification)
# The pipelines run the sweep's compactions side by side, one per thread; LAMMPS's case runs on 2
# MPI ranks. The shipped quick case takes about 2 minutes: it is labelled `long` as well as
# regression, and CI's run leaves it out (scripts/test.sh long runs it). The tiny cases of
# support/tiny_compaction.hpp share their folders (the peer decks reuse what the mould and
# periodic cell tests compacted), so those tests run one at a time.
# COST: the longest start first (a clean clone has no timings of its own for CTest to go by), so
# that the run does not end on one long test with the other core idle; seconds on the 2-core VM.
drpack_test_tier(regression
  "TinyPipeline.*" "PROCESSORS|2|COST|80"
  "QuickPipeline.*" "PROCESSORS|2|LABELS|long"
  "LammpsEngineCase.*" "PROCESSORS|2|COST|30|ENVIRONMENT|OMP_NUM_THREADS=1"
  "Section35/*" "COST|60|ENVIRONMENT|OMP_NUM_THREADS=1"
  "DensestByVibration.*" "COST|40|ENVIRONMENT|OMP_NUM_THREADS=1"
  "PeerDecks.*:CylinderMould.*:PeriodicCellCase.*" "RESOURCE_LOCK|tiny_compactions|ENVIRONMENT|OMP_NUM_THREADS=1")

# The readers' libFuzzer targets (tests/fuzz), one per reader, in a clang build with the
# library instrumented (-fsanitize=fuzzer-no-link): scripts/dev/fuzz.sh configures and runs them.
if(DRPACK_FUZZ)
  foreach(reader case grading csv lammps yade vtp drpk)
    add_executable(fuzz_${reader} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_${reader}.cpp)
    target_link_libraries(fuzz_${reader} PRIVATE drpack_lib)
    target_compile_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# The layout of every C++ file, where clang-format is installed (Debian clang-format).
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME format COMMAND ${PROJECT_SOURCE_DIR}/scripts/dev/format.sh --check)
  set_tests_properties(format PROPERTIES LABELS unit)
endif()
