#pragma once
// Hands out chunks of work 0..C-1 to the threads of a parallel region. Each thread first takes
// its own contiguous range from the front, then takes from the back of the others' ranges. Which
// thread computes a chunk does not change what the chunk computes, so results stay reproducible,
// while a core that runs slower for a while (a busy vCPU) simply ends up with fewer chunks.
#include <atomic>
#include <cstdint>
#include <memory>

namespace drpack {

class ChunkQueue {
 public:
  ChunkQueue() = default;
  // The queue is scratch, reset before every use: a copy (of an engine) starts empty.
  ChunkQueue(const ChunkQueue&) {}
  ChunkQueue& operator=(const ChunkQueue&) { return *this; }

  // Outside the parallel region: `chunks` split into `threads` equal contiguous ranges.
  void reset(int chunks, int threads) {
    if (threads != threads_) {
      ranges_ = std::make_unique<Range[]>(threads);
      threads_ = threads;
    }
    for (int t = 0; t < threads; ++t)
      ranges_[t].front_back.store(pack(chunks * t / threads, chunks * (t + 1) / threads),
                                  std::memory_order_relaxed);
  }

  // Inside: calls f(chunk) for every chunk this thread gets, until none are left. The region's
  // next barrier makes the chunks' results visible to all threads.
  template <class F>
  void run(int thread, F&& f) {
    for (int c; (c = take(thread, /*front=*/true)) >= 0;) f(c);
    for (int k = 1; k < threads_; ++k)
      for (int c; (c = take((thread + k) % threads_, /*front=*/false)) >= 0;) f(c);
  }

 private:
  // One cache line per range: the owner's claims do not slow the other threads down.
  struct alignas(64) Range {
    std::atomic<std::uint64_t> front_back{0};
  };
  static std::uint64_t pack(std::uint64_t front, std::uint64_t back) { return back << 32 | front; }

  int take(int range, bool front) {
    std::atomic<std::uint64_t>& fb = ranges_[range].front_back;
    std::uint64_t v = fb.load(std::memory_order_relaxed);
    for (;;) {
      const std::uint64_t f = v & 0xffffffffu, b = v >> 32;
      if (f >= b) return -1;
      const std::uint64_t next = front ? pack(f + 1, b) : pack(f, b - 1);
      if (fb.compare_exchange_weak(v, next, std::memory_order_relaxed))
        return static_cast<int>(front ? f : b - 1);
    }
  }

  std::unique_ptr<Range[]> ranges_;
  int threads_ = 0;
};

}  // namespace drpack
