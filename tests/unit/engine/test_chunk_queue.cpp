#include "drpack/engine/chunk_queue.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <chrono>
#include <thread>
#include <vector>

namespace drpack {
namespace {

// Runs one queue round with `threads` threads; a chunk takes `work`, and thread 0 can stall on
// its first chunk, as a busy vCPU would. Returns how often each chunk was handed out and by whom.
struct Round {
  std::vector<int> times_taken, taken_by;
};
Round run_round(int chunks, int threads, std::chrono::microseconds work = {}, bool stall = false) {
  ChunkQueue q;
  q.reset(chunks, threads);
  Round r{std::vector<int>(chunks, 0), std::vector<int>(chunks, -1)};
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    bool first = true;
#pragma omp barrier
    q.run(t, [&](int c) {
      std::this_thread::sleep_for(stall && t == 0 && first ? std::chrono::milliseconds(100) : work);
      first = false;
#pragma omp atomic
      ++r.times_taken[c];
      r.taken_by[c] = t;
    });
  }
  return r;
}

TEST(ChunkQueue, HandsOutEveryChunkExactlyOnce) {
  for (int threads : {1, 2, 3, 4})
    for (int chunks : {0, 1, 5, 16, 1000}) {
      const Round r = run_round(chunks, threads);
      for (int c = 0; c < chunks; ++c)
        ASSERT_EQ(r.times_taken[c], 1) << "chunk " << c << " of " << chunks << ", " << threads << " threads";
    }
}

TEST(ChunkQueue, OtherThreadsTakeOverTheChunksOfAStalledThread) {
  // Thread 0 owns chunks 0..7 of 16 but sleeps on the first it takes: the other thread does all
  // the rest, its own and thread 0's from the back of thread 0's range.
  const Round r = run_round(16, 2, std::chrono::milliseconds(1), /*stall=*/true);
  int by_thread_0 = 0;
  for (int c = 0; c < 16; ++c) by_thread_0 += r.taken_by[c] == 0;
  EXPECT_LE(by_thread_0, 1);
  EXPECT_EQ(r.taken_by[7], 1);
  EXPECT_EQ(r.taken_by[15], 1);
}

}  // namespace
}  // namespace drpack
