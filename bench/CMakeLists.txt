# Micro-benchmarks (Google Benchmark). Whole-engine throughput against LAMMPS: scripts/bench/bench.sh.
add_executable(drpack_micro_bench micro/bench_kernels.cpp)
target_link_libraries(drpack_micro_bench PRIVATE drpack_lib benchmark::benchmark benchmark::benchmark_main)
target_compile_options(drpack_micro_bench PRIVATE -Wall -Wextra -Wpedantic)
