// What the CPU backend's files share (cpu_backend.cc, cpu_backend_entropy.cc):
// running a body over θ slices in parallel on the backend's task arena.
#ifndef AMLOC_ENGINE_BACKEND_CPU_PARALLEL_H_
#define AMLOC_ENGINE_BACKEND_CPU_PARALLEL_H_

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace amloc::cpu {

// Returns i mod n in [0, n).
inline int Wrap(int i, int n) { return ((i % n) + n) % n; }

// Returns whether the row of `nx` values is all zero.
inline bool RowIsZero(const float* row, int nx) {
  return std::all_of(row, row + nx, [](float v) { return v == 0.0f; });
}

// Runs `body(it)` for every slice in parallel, one slice per task.
template <typename Body>
void ForEachSlice(tbb::task_arena& arena, int slices, const Body& body) {
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, slices, 1), [&](const tbb::blocked_range<int>& r) {
      for (int it = r.begin(); it != r.end(); ++it) body(it);
    });
  });
}

// Runs `body(order[t])` for every t in parallel; each worker takes runs of
// consecutive t.
template <typename Body>
void ForEachSliceInOrder(tbb::task_arena& arena, const std::vector<int>& order, const Body& body) {
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, order.size(), 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t t = r.begin(); t != r.end(); ++t) body(order[t]);
                      });
  });
}

}  // namespace amloc::cpu

#endif  // AMLOC_ENGINE_BACKEND_CPU_PARALLEL_H_
