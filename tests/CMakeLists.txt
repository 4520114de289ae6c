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
  gtest_discover_tests(drpack_${tier}_tests PROPERTIES LABELS ${tier} DISCOVERY_TIMEOUT 60)
endfunction()

drpack_test_tier(unit)
drpack_test_tier(verification)
drpack_test_tier(regression)

# The readers' mutation fuzzer (tests/fuzz): a short smoke run of each reader per CTest run;
# scripts/fuzz.sh runs each for as long as asked (10 minutes for the record in docs/).
add_executable(drpack_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_readers.cpp)
target_link_libraries(drpack_fuzz PRIVATE drpack_lib)
target_compile_options(drpack_fuzz PRIVATE -Wall -Wextra -Wpedantic)
foreach(kind case csv lammps yade vtp drpk)
  add_test(NAME fuzz_${kind} COMMAND drpack_fuzz ${kind} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${kind} 3)
  set_tests_properties(fuzz_${kind} PROPERTIES LABELS fuzz TIMEOUT 60)
endforeach()

# The layout of every C++ file, where clang-format is installed (Debian clang-format).
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME format COMMAND ${PROJECT_SOURCE_DIR}/scripts/format.sh --check)
  set_tests_properties(format PROPERTIES LABELS unit)
endif()
